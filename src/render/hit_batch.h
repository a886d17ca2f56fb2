#pragma once
// A tile's surface hits as structure of arrays (render/lanes.h): what the film rays hit,
// gathered one by one from Embree's answers, then lit by loops that run over SIMD lanes
// (render/tile_lanes.h).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/lanes.h"

namespace animconv::render {

class HitBatch {
 public:
  // Room for `capacity` hits, each with a sample on each of `shadowLights` light discs and
  // `aoSamples` ambient directions; empties the batch.
  void reset(size_t capacity, size_t shadowLights, size_t aoSamples);

  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  // A new hit's index; its lanes are the caller's to fill.
  size_t add() { return size_++; }

  // Where the hit is, its normals (both facing the viewer) and what it looks like.
  Vec3Lanes position, normal, geometric, toViewer, albedo;
  Vec3Lanes origin;  // where its occlusion rays start, just off the surface
  float* specular = nullptr;   // Reflectance::specular (render/shading.h)
  float* shininess = nullptr;
  float* figure = nullptr;     // 1 on a figure, 0 on the set (the rim lights figures only)

  // Per shadowing light: the sample on its disc, the point its shadow ray aims at, and 1 if
  // that ray reached the light, 0 if something blocked it.
  std::vector<Vec2Lanes> lightDisc;
  std::vector<Vec3Lanes> lightPoint;
  std::vector<float*> lightOpen;
  // Per ambient ray: its sample on the disc. `ambientOpen` counts the rays nothing blocked.
  std::vector<Vec2Lanes> ambientDisc;
  float* ambientOpen = nullptr;

  Vec2Lanes film;      // per tile sample, before tracing: its point on the film in pixels
  Vec3Lanes rayDir;    // the direction of the film rays, then of the occlusion rays being
                       // traced, one kind at a time
  Vec3Lanes radiance;  // what the hit sends to the camera
  // The same light split for the shadow filter (render/shadow_filter.h): what would reach the
  // camera if no occlusion ray were blocked, of it what the shadow rays and the ambient rays
  // carry, and the luminance of the part of each that they found blocked.
  Vec3Lanes unblocked, shadowLight, ambientLight;
  float* shadowBlocked = nullptr;
  float* ambientBlocked = nullptr;

 private:
  std::vector<float> storage_;
  size_t size_ = 0, capacity_ = 0;
};

}  // namespace animconv::render
