#pragma once
// The still plate: one camera's view of the still set alone through many film samples per
// pixel (FrameSettings::stillSamples), each with its share of the set's own shadow and ambient
// rays — per pixel, the light, the mean shading normal and the mean depth. It is most of a set
// layer's rays (render/set_layer.h) and depends on the camera, the set, the lights and the
// settings alone, not on the frames; so a clip keeps the plate of each camera it has drawn
// through, and a layer built again for that camera — a cut back to a camera setup
// (direction/direct.h) — takes the plate instead of tracing it again, with the same bytes.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::render {

struct StillPlate {
  // Per pixel, y * width + x.
  std::vector<glm::vec3> light, normal;  // normal: facing the camera; zero where only the background is seen
  std::vector<float> depth;

  explicit StillPlate(size_t pixels) : light(pixels, glm::vec3(0.0f)), normal(pixels, glm::vec3(0.0f)), depth(pixels, 0.0f) {}
  static size_t bytesFor(size_t pixels) { return pixels * (2 * sizeof(glm::vec3) + sizeof(float)); }
  size_t bytes() const { return bytesFor(light.size()); }
};

}  // namespace animconv::render
