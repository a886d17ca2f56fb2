#pragma once
// An axis-aligned box, its overlap with another and the slab test of a ray segment against
// it: the set layer asks these before sending a ray to Embree, since most of a frame's rays
// pass far from the figures.
#include <algorithm>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace animconv::render {

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  void extend(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool empty() const { return lo.x > hi.x; }
  Box grown(float by) const { return {lo - glm::vec3(by), hi + glm::vec3(by)}; }
};

inline bool overlap(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}

// Whether the segment from `org` along `dir` (components of 1/dir in `invDir`) up to
// distance `tfar` meets the box.
inline bool segmentMeets(const Box& b, glm::vec3 org, glm::vec3 invDir, float tfar) {
  const glm::vec3 t0 = (b.lo - org) * invDir, t1 = (b.hi - org) * invDir;
  const glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
  // Pairwise, not std::max({...}): the initializer list became a loop the compiler kept.
  const float enter = std::max(std::max(near.x, near.y), std::max(near.z, 0.0f));
  const float leave = std::min(std::min(far.x, far.y), std::min(far.z, tfar));
  return enter <= leave;
}

inline bool segmentMeetsAny(const std::vector<Box>& boxes, glm::vec3 org, glm::vec3 dir, float tfar) {
  const glm::vec3 inv = 1.0f / dir;
  for (const Box& b : boxes)
    if (segmentMeets(b, org, inv, tfar)) return true;
  return false;
}

}  // namespace animconv::render
