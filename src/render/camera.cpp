#include "render/camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace animconv::render {

namespace {
glm::vec3 vec(const direction::Point& v) {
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

CameraRig cameraOf(const direction::Shot& shot, float aspect) {
  return CameraRig::lookAt(vec(shot.position), vec(shot.target), static_cast<float>(shot.fovDegrees), aspect);
}

}  // namespace animconv::render
