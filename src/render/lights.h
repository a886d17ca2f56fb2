#pragma once
// The lights: the scene's key, fill and rim, or a default three-point rig. Only the key is
// an area light and casts (soft) shadows; the fill and rim shape the figures cheaply, and
// ambient occlusion grounds everything.
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace animconv::render {

struct RenderLight {
  glm::vec3 position{0.0f};
  glm::vec3 irradiance{1.0f};   // colour * intensity, at the stage centre
  float radius = 0.0f;          // > 0: a sphere light sampled for soft shadows
  bool castsShadow = false;
  bool figuresOnly = false;     // the rim: it outlines the figures and leaves the set alone
  float referenceDistance2 = 1; // squared distance to the stage centre (inverse-square falloff)
};

struct LightRig {
  std::vector<RenderLight> lights;
  glm::vec3 ambient{0.0f};      // sky term, scaled by ambient occlusion
};

// A light's `intensity` is its irradiance where the agents stand (the midpoint between them,
// at chest height); it falls off with the inverse square of the distance elsewhere.
LightRig lightsFor(const scene::Scene& scene);

}  // namespace animconv::render
