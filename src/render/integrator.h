#pragma once
// Ray tracing one frame: tiles in parallel (a plain tbb::parallel_for over 16x16 tiles, as
// pbrt-v4 does), each tile traced as a wavefront: its primary rays as one coherent Embree
// stream, then its shadow and ambient-occlusion rays, then shading.
// Given the clip's set layer (render/set_layer.h), a frame traces the figures only.
#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/json_fields.h"
#include "render/camera.h"
#include "render/lights.h"
#include "render/ray_packets.h"
#include "render/render_scene.h"

namespace animconv::render {

// The side of a tile in pixels; the set layer keeps what it knows of the set per tile too.
inline constexpr int kTileSize = 16;

struct FrameSettings {
  int width = 1280;
  int height = 720;
  int spp = 4;
  int aoSamples = 1;            // ambient-occlusion rays per pixel sample
  float aoDistance = 0.5f;      // metres: occluders farther than this do not darken
  // The set's own shadows and ambient occlusion are the same in every frame, so the set layer
  // traces them once per clip with many rays: each pixel's set points send this many rays
  // toward each shadowing light and as many ambient rays, spread over its samples (at least
  // one per sample). A frame's rays then only ask what the figures block (render/set_layer.h).
  int setRaysPerPixel = 64;
  // The set layer also sees each pixel of the still set through this many film samples (at
  // least spp), so the set's edges are antialiased once, for the clip (render/set_layer.h).
  int stillSamplesPerPixel = 16;
  uint32_t stillSamples() const { return static_cast<uint32_t>(std::max(stillSamplesPerPixel, spp)); }
  // The set's own rays of each of those samples: setRaysPerPixel over them, at least one.
  uint32_t setRaysPerSample() const {
    const int still = static_cast<int>(stillSamples());
    return static_cast<uint32_t>(std::max(1, (setRaysPerPixel + still - 1) / still));
  }
  // How rays go to Embree: a tile's film rays as one coherent stream (rtcIntersect1M), its
  // shadow and ambient rays as packets of the device's width (render/ray_packets.h).
  // scripts/bench.d/60-render measures each mix.
  using OcclusionRays = render::OcclusionRays;
  bool primaryStreams = true;
  OcclusionRays occlusionRays = OcclusionRays::Packets;
  // Pools each pixel's blocked share of light with its neighbours' (render/shadow_filter.h),
  // below 64 samples per pixel.
  bool shadowFilter = true;
  uint64_t seed = 1;            // the scene's seed

  // Draws with `samples` film samples per pixel, and sets the set layer's samples and rays that
  // go with them (whatever they were): kStillSamplesPerFilmSample and kSetRaysPerFilmSample for
  // each film sample, up to the 16 and 64 above, reached at 4 spp. At the preview's 1 spp the
  // full plate's rays would buy still light far cleaner than the grain of the film samples
  // beside it; a frame's own set rays per sample stay the same (docs/render.md).
  static constexpr int kStillSamplesPerFilmSample = 4, kSetRaysPerFilmSample = 16;
  void useSamplesPerPixel(int samples);
};
// Every setting is part of the key of the frames on disk (render/frame_key.h): a member
// missing from this list does not compile.
constexpr auto jsonFields(const FrameSettings*) {
  using S = FrameSettings;
  return std::tuple{jsonField("width", &S::width), jsonField("height", &S::height), jsonField("spp", &S::spp),
                    jsonField("aoSamples", &S::aoSamples), jsonField("aoDistance", &S::aoDistance),
                    jsonField("setRaysPerPixel", &S::setRaysPerPixel),
                    jsonField("stillSamplesPerPixel", &S::stillSamplesPerPixel),
                    jsonField("primaryStreams", &S::primaryStreams), jsonField("occlusionRays", &S::occlusionRays),
                    jsonField("shadowFilter", &S::shadowFilter), jsonField("seed", &S::seed)};
}

// Linear RGB, row after row from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

class SetLayer;

struct RayCounts {
  std::atomic<uint64_t> primary{0}, occlusion{0};
  uint64_t total() const { return primary.load() + occlusion.load(); }
};

// Every ray a frame traced against the whole scene, as it was before tracing (for the
// raw-Embree measurement, which renders without the set layer).
struct RayLog {
  std::mutex mutex;
  std::vector<RTCRay> primary, occlusion;
};

Image renderFrame(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
                  const FrameSettings& settings, int64_t frame, RayCounts* counts = nullptr,
                  RayLog* log = nullptr, const SetLayer* layer = nullptr);

}  // namespace animconv::render
