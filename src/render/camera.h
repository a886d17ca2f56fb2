#pragma once
// The pinhole camera: the scene's camera when it names one, otherwise a two-shot that frames
// both agents from the waist up, so their faces, hands and the counter read at 1280x720.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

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

// The two-shot: perpendicular to the line between the agents, on the side away from the back
// wall, far enough that both figures (tops at `figureTop`) and their gesture space fit.
CameraRig defaultTwoShot(const scene::Scene& scene, float figureTop, float aspect);

CameraRig cameraFor(const scene::Scene& scene, float figureTop, float aspect);

class AnimationClip;
class RenderScene;

// The camera of a whole clip on a width x height film: the scene's, or the two-shot framed on
// the figures as they stand at the clip's first frame (1.8 m tall when it has none).
CameraRig clipCamera(const scene::Scene& scene, const RenderScene& world, const AnimationClip& clip, int width,
                     int height);

}  // namespace animconv::render
