#pragma once
// Surface appearance: the materials of the figures' parts and the set, and the small
// functions of the shading model (docs/render.md): diffuse with a soft normalized
// Blinn-Phong highlight, sharp for the eyes so they catch the key light.
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "render/mesh.h"

namespace animconv::render {

// The reflectance of a part ("skin", "iris", "counter"...) with its base colour.
Material materialForPart(const std::string& part, glm::vec3 color);

// Diffuse plus highlight for one light direction (all vectors unit, facing the viewer).
glm::vec3 reflectLight(const Material& m, glm::vec3 albedo, glm::vec3 n, glm::vec3 toViewer,
                       glm::vec3 toLight);

// The printed lines and amount box of a check, as a darkening factor on its top face.
float checkPrint(glm::vec3 uvw);

// What a ray that leaves the set sees.
glm::vec3 background(glm::vec3 dir);

// Linear radiance to 8-bit sRGB, with a soft shoulder above 0.8 instead of a hard clip.
uint8_t encodeSrgb8(float linear);

}  // namespace animconv::render
