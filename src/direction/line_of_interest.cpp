#include "direction/line_of_interest.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace animconv::direction {

std::pair<size_t, size_t> widestPair(const scene::Scene& scene) {
  auto apart = [&](size_t i, size_t j) {
    const auto& p = scene.agents[i].position;
    const auto& q = scene.agents[j].position;
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  };
  size_t a = 0, b = scene.agents.size() > 1 ? 1 : 0;
  for (size_t i = 0; i < scene.agents.size(); ++i)
    for (size_t j = i + 1; j < scene.agents.size(); ++j)
      if (apart(i, j) > apart(a, b)) a = i, b = j;
  return {a, b};
}

glm::vec3 cameraSide(glm::vec3 a, glm::vec3 b) {
  glm::vec3 axis = b - a;
  axis.y = 0;
  const float length = glm::length(axis);
  axis = length > 1e-4f ? axis / length : glm::vec3(1, 0, 0);
  glm::vec3 side(-axis.z, 0, axis.x);
  // The same side whichever of the two speaks: look at the back wall, not from it.
  if (side.z < -1e-6f || (std::abs(side.z) <= 1e-6f && side.x < 0)) side = -side;
  return side;
}

float distanceOnCameraSide(glm::vec3 a, glm::vec3 b, glm::vec3 p) {
  glm::vec3 d = p - a;
  d.y = 0;
  return glm::dot(d, cameraSide(a, b));
}

}  // namespace animconv::direction
