#include "render/camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "render/animation_clip.h"
#include "render/render_scene.h"

namespace animconv::render {

namespace {
glm::vec3 vec(const scene::Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}
}  // namespace

CameraRig CameraRig::lookAt(glm::vec3 eye, glm::vec3 target, float fovDegrees, float aspect) {
  CameraRig c;
  c.eye = eye;
  c.forward = glm::normalize(target - eye);
  glm::vec3 worldUp(0, 1, 0);
  if (std::abs(glm::dot(c.forward, worldUp)) > 0.999f) worldUp = {0, 0, -1};
  c.right = glm::normalize(glm::cross(c.forward, worldUp));
  c.up = glm::cross(c.right, c.forward);
  c.tanHalfFov = std::tan(glm::radians(fovDegrees) * 0.5f);
  c.aspect = aspect;
  return c;
}

CameraRig defaultTwoShot(const scene::Scene& scene, float figureTop, float aspect) {
  const glm::vec3 a = vec(scene.agents[0].position), b = vec(scene.agents[1].position);
  const glm::vec3 mid = 0.5f * (a + b);
  glm::vec3 axis = b - a;
  axis.y = 0;
  const float separation = glm::length(axis);
  axis = separation > 1e-4f ? axis / separation : glm::vec3(1, 0, 0);
  glm::vec3 side(-axis.z, 0, axis.x);
  if (side.z < 0) side = -side;  // the back wall is at -z: look at it, not from it
  // Vertical framing: from a little above the heads down to below the counter top, where
  // the hands gesture (§4.5); horizontal: both figures and their gesture space.
  const float top = figureTop + 0.12f, bottom = std::max(0.0f, figureTop - 1.15f);
  const float fov = 28.0f;
  const float tanHalf = std::tan(glm::radians(fov) * 0.5f);
  const float width = separation + 0.8f;
  const float distance = std::max((top - bottom) * 0.5f / tanHalf, width * 0.5f / (tanHalf * aspect));
  const float centreY = 0.5f * (top + bottom);
  const glm::vec3 target(mid.x, centreY, mid.z);
  // Slightly above the faces, looking down a little, as a person standing would.
  const glm::vec3 eye = target + side * distance + glm::vec3(0, 0.18f, 0);
  return CameraRig::lookAt(eye, target, fov, aspect);
}

CameraRig cameraFor(const scene::Scene& scene, float figureTop, float aspect) {
  const auto& c = scene.stage.camera;
  if (c.isDefault) return defaultTwoShot(scene, figureTop, aspect);
  return CameraRig::lookAt(vec(c.position), vec(c.target), static_cast<float>(c.fovDegrees), aspect);
}

CameraRig clipCamera(const scene::Scene& scene, const RenderScene& world, const AnimationClip& clip, int width,
                     int height) {
  glm::vec3 lo, hi;
  world.figureBounds(clip.pose(0), lo, hi);
  const float figureTop = hi.y > lo.y ? hi.y : 1.8f;
  return cameraFor(scene, figureTop, static_cast<float>(width) / static_cast<float>(height));
}

}  // namespace animconv::render
