#pragma once
// Surface appearance: the materials of the figures' parts and the set, and the small
// functions of the shading model (docs/render.md): diffuse with a soft normalized
// Blinn-Phong highlight, sharp for the eyes so they catch the key light.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "render/mesh.h"

namespace animconv::render {

// The reflectance of a part ("skin", "iris", "counter"...) with its base colour.
Material materialForPart(const std::string& part, glm::vec3 color);

// What the highlight of a material needs per light: its normalized strength and exponent.
struct Reflectance {
  float specular = 0.0f;   // specular * (shininess + 8) / 8: normalized Blinn-Phong keeps the
  float shininess = 1.0f;  // highlight's energy put as it narrows
  static Reflectance of(const Material& m) { return {m.specular * (m.shininess + 8.0f) / 8.0f, m.shininess}; }
};

// Diffuse plus highlight for one light direction (all vectors unit, facing the viewer).
// Inline and branch-free: it runs for every light of every sample, as a lane of a SIMD loop
// (render/tile_lanes.h) or one by one.
inline glm::vec3 reflectLight(const Reflectance& r, glm::vec3 albedo, glm::vec3 n, glm::vec3 v, glm::vec3 l) {
  const float ndotl = glm::dot(n, l);
  const glm::vec3 h = glm::normalize(l + v);
  const float ndoth = std::max(glm::dot(n, h), 0.0f);
  // The power is Schlick's rational stand-in, x / (n - n x + x) ("An Inexpensive BRDF Model
  // for Physically-based Rendering", 1994): the same lobe to the eye, without a pow per light.
  const float lobe = ndoth / (r.shininess - r.shininess * ndoth + ndoth);
  const glm::vec3 lit = (albedo + glm::vec3(r.specular * lobe)) * ndotl;
  return ndotl > 0.0f ? lit : glm::vec3(0.0f);
}

// The printed lines and amount box of a check, as a darkening factor on its top face.
float checkPrint(glm::vec3 uvw);

// What a ray that leaves the set sees.
glm::vec3 background(glm::vec3 dir);

// Linear radiance to 8-bit sRGB, with a soft shoulder above 0.8 instead of a hard clip.
uint8_t encodeSrgb8(float linear);
// The same for n values, a frame's at a time, with the table's lookups inlined.
void encodeSrgb8(const float* linear, uint8_t* out, size_t n);

}  // namespace animconv::render
