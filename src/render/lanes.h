#pragma once
// A vector quantity kept as one array per coordinate (structure of arrays): a loop over j
// that reads and writes lane j of such arrays vectorizes, where an array of glm::vec3 would
// interleave the coordinates.
#include <cstddef>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace animconv::render {

struct Vec2Lanes {
  float* x = nullptr;
  float* y = nullptr;
  glm::vec2 operator[](size_t j) const { return {x[j], y[j]}; }
  void set(size_t j, glm::vec2 v) const { x[j] = v.x, y[j] = v.y; }
};

struct Vec3Lanes {
  float* x = nullptr;
  float* y = nullptr;
  float* z = nullptr;
  glm::vec3 operator[](size_t j) const { return {x[j], y[j], z[j]}; }
  void set(size_t j, glm::vec3 v) const { x[j] = v.x, y[j] = v.y, z[j] = v.z; }
};

}  // namespace animconv::render
