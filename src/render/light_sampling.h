#pragma once
// What light reaches a shaded point (docs/render.md#shading): the rays it sends, one to a
// sampled point on each shadowing light's disc, then its ambient-occlusion rays over the
// hemisphere of its normal, and the radiance each light adds when nothing blocks it. The
// integrator and the set layer (render/set_layer.h) share these, so a set point lit from the
// layer and the same point lit directly get the same light.
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "render/lights.h"
#include "render/render_scene.h"
#include "render/shading.h"
#include "render/cmj_table.h"

namespace animconv::render {

inline constexpr size_t kMaxShadowLights = 8;

// Sampling dimensions of a pixel's patterns (render/sampler.h).
inline constexpr uint32_t kFilmDimension = 0, kAmbientDimension = 1, kLightDimension = 2;

// The set and the camera do not move during a clip, so the film's samples and the light
// samples of set surfaces are drawn for this one "frame": a still part of the picture keeps
// its grain instead of shimmering, and the set layer can light it once for the whole clip.
// The figures' light samples are drawn anew for every frame.
inline constexpr int64_t kStillFrame = -1;

// A pixel's light-sampling patterns for one frame: one per shadowing light, one for ambient.
struct LightPatterns {
  uint32_t ambient = 0;
  std::array<uint32_t, kMaxShadowLights> light{};
};
LightPatterns lightPatterns(uint64_t pixelKey, size_t shadowLights);  // render/sampler.h

// The light samplers of a frame's settings: sample i of a pixel's `spp` draws its point on each
// key light from `light` and its ambient directions i * aoSamples ... from `ambient`.
struct LightSamplers {
  LightSamplers(uint32_t spp, uint32_t aoPerSample)
      : light(CmjTable::of(spp)), ambient(CmjTable::of(spp * aoPerSample)), aoSamples(aoPerSample) {}
  std::shared_ptr<const CmjTable> light, ambient;
  uint32_t aoSamples;
};

RTCRay makeRay(glm::vec3 org, glm::vec3 dir, float tfar);

// Faces the hit's normals toward the viewer and returns the point occlusion rays start from.
glm::vec3 prepareHit(SurfaceHit& hit, glm::vec3 toViewer);

// Writes the occlusion rays of a pixel's sample `i` at the hit to `rays`: one to each light
// of `shadowLights` (its sampled point to `lightPoints`), then the ambient rays; returns how
// many. The caller sizes both arrays once per tile, so no ray pays for a vector's growth.
size_t writeOcclusionRays(const SurfaceHit& hit, glm::vec3 origin, const LightRig& lights,
                          const std::vector<size_t>& shadowLights, const LightPatterns& patterns,
                          const LightSamplers& samplers, uint32_t i, float aoDistance, RTCRay* rays,
                          glm::vec3* lightPoints);

// The surface's diffuse colour at the hit (a check's print darkens it).
glm::vec3 albedoAt(const SurfaceHit& hit);

// The radiance `light` adds at the hit from its point `target` when nothing blocks it.
inline glm::vec3 lightTerm(const RenderLight& light, const SurfaceHit& hit, glm::vec3 albedo, glm::vec3 toViewer,
                           glm::vec3 target) {
  const glm::vec3 d = target - hit.position;
  const float inverse = 1.0f / std::sqrt(std::max(glm::dot(d, d), 1e-4f));
  const glm::vec3 e = light.irradiance * (light.referenceDistance2 * inverse * inverse);
  return e * reflectLight(*hit.material, albedo, hit.normal, toViewer, d * inverse);
}

// Whether `light` shines on the hit at all (the rim lights the figures only).
inline bool lights(const RenderLight& light, const SurfaceHit& hit) { return hit.figure || !light.figuresOnly; }

// The indices of the lights that cast shadows, in rig order.
std::vector<size_t> shadowLightsOf(const LightRig& rig);

}  // namespace animconv::render
