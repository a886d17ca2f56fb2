#include "direction/bounds.h"

#include <glm/common.hpp>

namespace animconv::direction {

void Bounds::add(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
void Bounds::add(const Bounds& b) {
  if (!b.empty()) add(b.lo), add(b.hi);
}
bool Bounds::contains(glm::vec3 p) const {
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}
std::vector<glm::vec3> Bounds::corners() const {
  std::vector<glm::vec3> c;
  for (int i = 0; i < 8; ++i) c.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  return c;
}

}  // namespace animconv::direction
