#pragma once
// An axis-aligned box in the world, as the camera frames it: a head, a hand, a figure.
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::direction {

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  bool empty() const { return lo.x > hi.x; }
  void add(glm::vec3 p);
  void add(const Bounds& b);
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  bool contains(glm::vec3 p) const;
  std::vector<glm::vec3> corners() const;
};

}  // namespace animconv::direction
