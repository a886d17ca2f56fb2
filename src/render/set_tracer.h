#pragma once
// What the still set alone shows through one pixel, for the set layer (render/set_layer.h):
// traced once per clip, so it affords many rays.
//  - The pixel's still samples (FrameSettings::stillSamples, at least spp film points): the
//    set's light through each, with the set's own shadows and ambient occlusion from many
//    rays; their mean is what the pixel shows wherever no figure covers it.
//  - Its spp film samples, where a frame's figures may cover part of the pixel: each one's
//    light the same way, and the sample's own shadow and ambient rays (one per shadowing
//    light, aoSamples ambient, as a figure's hit sends), which the frames ask again against
//    the figures, with the light each carries unless the set itself blocks it.
// All of a pixel's rays of one kind go to Embree together, as packets (render/ray_packets.h).
#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "render/box.h"
#include "render/camera.h"
#include "render/cmj_table.h"
#include "render/light_sampling.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/shading.h"

namespace animconv::render {

struct FrameSettings;

// An occlusion ray of a set sample that some figure may block, and the radiance it takes off
// when one does.
struct SetRay {
  glm::vec3 dir{0.0f};
  glm::vec3 radiance{0.0f};  // zero: the set blocks it, or no figure comes near it
};

// One pixel's still part.
struct StillPixel {
  glm::vec3 light{0.0f};
  glm::vec3 normal{0.0f};  // mean shading normal, facing the camera; zero: the background
  float depth = 0.0f;      // mean, the background at kBackgroundDepth
};

// One film sample of the pixel.
struct SetSample {
  float distance = 0.0f;   // infinite: the background
  glm::vec3 light{0.0f};   // with the set's own shadows and ambient occlusion
  glm::vec3 origin{0.0f};  // where its rays start
  bool reachable = false;  // some figure of the frames to render may block one of its rays
};

class SetTracer {
 public:
  // `figureSpace`: every box a figure occupies in the frames to render; only the rays that
  // meet one are kept.
  SetTracer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights, const FrameSettings& s,
            const std::vector<Box>& figureSpace);

  size_t raysPerSample() const { return shadowLights_.size() + aoSamples_; }
  size_t shadowRays() const { return shadowLights_.size(); }

  // Pixel (x, y): its still part and its spp samples (samples[i]), with each sample's
  // raysPerSample() rays (rays[i * raysPerSample() ...]). With `pixel` null the camera's
  // still plate has the pixel and its samples' light: only the samples' distance, origin and
  // rays are traced, and samples[i].light is left out. What is traced does not depend on
  // whether the rest is.
  void trace(int x, int y, StillPixel* pixel, SetSample* samples, SetRay* rays);

 private:
  struct Hit {
    SurfaceHit surface;
    glm::vec3 origin{0.0f}, albedo{0.0f}, toViewer{0.0f};
  };
  // A ray to trace against the set, and what it carries if open: one of the set's own rays
  // (slot -1) adds to its hit's light; a sample's ray that the frames ask again (slot: its
  // index in trace()'s `rays`) keeps the radiance.
  struct Own {
    uint32_t hit;
    int32_t slot;
    glm::vec3 radiance;
  };
  // Film rays through `count` points of the pixel (`film` of pattern `pattern`) against the
  // set: hits_[first ...], and their light from the lights that cast no shadow.
  void traceFilm(int x, int y, const CmjTable& film, uint32_t pattern, uint32_t count, size_t first);
  // Queues the set's own rays of hit h, sample i of `samplers`' patterns.
  void queueOwnRays(size_t h, uint32_t i, const LightSamplers& samplers, const LightPatterns& patterns);

  const RenderScene& scene_;
  const CameraRig& camera_;
  const LightRig& rig_;
  const std::vector<Box>& figureSpace_;
  std::vector<size_t> shadowLights_;
  int width_, height_;
  uint32_t spp_, still_;
  size_t aoSamples_;
  float aoDistance_;
  int packetWidth_;
  std::shared_ptr<const CmjTable> film_, stillFilm_;
  LightSamplers samplers_, stillSamplers_;
  uint64_t seed_;
  RTCIntersectContext ctx_, occlusionCtx_;  // film rays, occlusion rays
  // A pixel's buffers, kept from pixel to pixel.
  std::vector<RTCRayHit> film_rays_;
  std::vector<Hit> hits_;
  std::vector<bool> sawSet_;
  std::vector<glm::vec3> light_;
  std::vector<RTCRay> rays_, occlusion_;
  std::vector<Own> own_;
  std::vector<glm::vec3> lightPoints_;
};

}  // namespace animconv::render
