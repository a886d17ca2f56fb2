#include "render/mesh.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace animconv::render {

std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& idx) {
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const uint32_t i[3] = {idx[t], idx[t + 1], idx[t + 2]};
    const glm::vec3 face = glm::cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]);
    if (glm::dot(face, face) == 0.0f) continue;
    const glm::vec3 fn = glm::normalize(face);
    for (int k = 0; k < 3; ++k) {
      // Weighted by the corner's angle, so a vertex's normal does not depend on how the
      // surface around it happens to be split into triangles.
      const glm::vec3 a = p[i[(k + 1) % 3]] - p[i[k]], b = p[i[(k + 2) % 3]] - p[i[k]];
      const float la = glm::length(a), lb = glm::length(b);
      if (la == 0.0f || lb == 0.0f) continue;
      const float angle = std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
      n[i[k]] += fn * angle;
    }
  }
  for (auto& v : n) {
    const float len = glm::length(v);
    v = len > 0.0f ? v / len : glm::vec3(0, 1, 0);
  }
  return n;
}

}  // namespace animconv::render
