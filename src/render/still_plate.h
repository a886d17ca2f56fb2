#pragma once
// The still plate: one camera's view of the still set alone. Through many film samples per
// pixel (FrameSettings::stillSamples), each with its share of the set's own shadow and ambient
// rays: per pixel, the light, the mean shading normal and the mean depth. Through the pixel's
// spp film samples, the same way: each one's distance and light, which a frame takes where a
// figure covers part of the pixel. It is most of a set layer's rays (render/set_layer.h) and
// depends on the camera, the set, the lights and the settings alone, not on the frames; so a
// clip keeps the plate of each camera it has drawn through, and a layer built again for that
// camera — a cut back to a camera setup (direction/direct.h), a farm task after the plates
// task — takes the plate instead of tracing it again, with the same bytes, and traces only
// the samples' rays that the figures of its frames may block.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::render {

struct StillPlate {
  // Per pixel, y * width + x.
  std::vector<glm::vec3> light, normal;  // normal: facing the camera; zero where only the background is seen
  std::vector<float> depth;
  // Per film sample, (y * width + x) * spp + i: the distance along its ray to the set
  // (infinite: the background) and its light while no figure is in the way
  // (SetLayer::light). Neither depends on the figures either, and the light is most of a
  // layer's rays once the pixels are traced (each sample's share of the set's own rays).
  std::vector<float> sampleDistance;
  std::vector<glm::vec3> sampleLight;

  StillPlate(size_t pixels, size_t spp)
      : light(pixels, glm::vec3(0.0f)), normal(pixels, glm::vec3(0.0f)), depth(pixels, 0.0f),
        sampleDistance(pixels * spp, 0.0f), sampleLight(pixels * spp, glm::vec3(0.0f)) {}
  static size_t bytesFor(size_t pixels, size_t spp) {
    return pixels * (2 * sizeof(glm::vec3) + sizeof(float)) + pixels * spp * (sizeof(float) + sizeof(glm::vec3));
  }
  size_t pixels() const { return depth.size(); }
  // Copies `band`, a plate of consecutive pixels (a band of rows, traced apart: docs/farm.md),
  // into this one from pixel `firstPixel` on; the samples per pixel must match.
  void place(const StillPlate& band, size_t firstPixel) {
    const size_t spp = samplesPerPixel();
    std::copy(band.light.begin(), band.light.end(), light.begin() + static_cast<std::ptrdiff_t>(firstPixel));
    std::copy(band.normal.begin(), band.normal.end(), normal.begin() + static_cast<std::ptrdiff_t>(firstPixel));
    std::copy(band.depth.begin(), band.depth.end(), depth.begin() + static_cast<std::ptrdiff_t>(firstPixel));
    const auto at = static_cast<std::ptrdiff_t>(firstPixel * spp);
    std::copy(band.sampleDistance.begin(), band.sampleDistance.end(), sampleDistance.begin() + at);
    std::copy(band.sampleLight.begin(), band.sampleLight.end(), sampleLight.begin() + at);
  }
  size_t samplesPerPixel() const { return depth.empty() ? 0 : sampleDistance.size() / depth.size(); }
  size_t bytes() const { return bytesFor(pixels(), samplesPerPixel()); }
};

}  // namespace animconv::render
