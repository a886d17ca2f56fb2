#pragma once
// The pinhole camera. Where it stands and looks in each frame is the direction stage's
// choice (shots.json, src/direction/); the renderer only aims its film rays.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "direction/shots.h"

namespace animconv::render {

struct CameraRig {
  glm::vec3 eye{0.0f}, forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};
  float tanHalfFov = 0.36f;   // vertical
  float aspect = 16.0f / 9.0f;

  static CameraRig lookAt(glm::vec3 eye, glm::vec3 target, float fovDegrees, float aspect);
  // The direction through the film point (sx, sy) in [0,1]^2, (0,0) the top left corner.
  // Inline: a tile's film rays are aimed in a SIMD loop (render/tile_lanes.h).
  glm::vec3 direction(float sx, float sy) const {
    const float x = (2.0f * sx - 1.0f) * tanHalfFov * aspect;
    const float y = (1.0f - 2.0f * sy) * tanHalfFov;
    return glm::normalize(forward + x * right + y * up);
  }
  // The direction through the point u in [0,1)^2 of pixel (x, y) of a width x height film.
  glm::vec3 direction(int x, int y, glm::vec2 u, int width, int height) const {
    return direction(glm::vec2(static_cast<float>(x) + u.x, static_cast<float>(y) + u.y), width, height);
  }
  // The direction through the film point f in pixels, (0, 0) the top left corner.
  glm::vec3 direction(glm::vec2 f, int width, int height) const {
    return direction(f.x / static_cast<float>(width), f.y / static_cast<float>(height));
  }
};

// The camera of a shot, on a film of `aspect` (the shot's vertical field of view is kept).
CameraRig cameraOf(const direction::Shot& shot, float aspect);

}  // namespace animconv::render
