#include "render/lights.h"

#include <glm/geometric.hpp>

namespace animconv::render {

namespace {
glm::vec3 vec(const scene::Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}
}  // namespace

LightRig lightsFor(const scene::Scene& scene) {
  std::vector<scene::Light> lights = scene.stage.lights;
  if (lights.empty()) {
    // Three-point lighting: a warm key high at the front left, a cool weaker fill from the
    // front right, and a rim from behind and above that separates the figures from the wall.
    lights.push_back({"key", {-1.6, 3.2, 3.0}, {1.0, 0.95, 0.88}, 0.72, 0.30});
    lights.push_back({"fill", {2.4, 1.6, 2.6}, {0.80, 0.88, 1.0}, 0.22, 0.0});
    lights.push_back({"rim", {0.4, 3.0, -1.5}, {1.0, 0.97, 0.92}, 0.50, 0.0});
  }
  // The lights' strengths are given at the group's centre, at chest height.
  glm::vec3 centre(0.0f);
  for (const auto& a : scene.agents) centre += vec(a.position);
  centre = centre / static_cast<float>(scene.agents.size()) + glm::vec3(0, 1.3f, 0);
  LightRig rig;
  for (const auto& l : lights) {
    RenderLight r;
    r.position = vec(l.position);
    r.irradiance = vec(l.color) * static_cast<float>(l.intensity);
    r.radius = static_cast<float>(l.radius);
    r.castsShadow = l.kind == "key";
    r.figuresOnly = l.kind == "rim";
    const glm::vec3 d = r.position - centre;
    r.referenceDistance2 = std::max(glm::dot(d, d), 1e-4f);
    rig.lights.push_back(r);
  }
  rig.ambient = glm::vec3(0.15f, 0.16f, 0.18f);
  return rig;
}

}  // namespace animconv::render
