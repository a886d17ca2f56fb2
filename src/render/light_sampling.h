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

// A shadow ray runs along target - origin, not made unit, up to t = kShadowRayReach: just short
// of the light's point, so the light's own surface never blocks it.
inline constexpr float kShadowRayReach = 0.999f;

// The depth the shadow filter gives the background (render/shadow_filter.h), in metres.
inline constexpr float kBackgroundDepth = 1e4f;

// Sampling dimensions of a pixel's patterns (render/sampler.h): the film, the ambient and key
// light rays a frame traces, then the many rays the set layer spends on the set's own shadows
// and ambient occlusion (one dimension per shadowing light).
inline constexpr uint32_t kFilmDimension = 0, kAmbientDimension = 1, kLightDimension = 2;
inline constexpr uint32_t kSetAmbientDimension = kLightDimension + static_cast<uint32_t>(kMaxShadowLights);
inline constexpr uint32_t kSetLightDimension = kSetAmbientDimension + 1;
inline constexpr uint32_t kStillFilmDimension = kSetLightDimension + static_cast<uint32_t>(kMaxShadowLights);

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
// The patterns of the set's own rays (kSetAmbientDimension, kSetLightDimension + l).
LightPatterns setLightPatterns(uint64_t pixelKey, size_t shadowLights);

// The light samplers of a frame's settings: sample i of a pixel's `spp` draws its point on each
// key light from `light` and its ambient directions i * aoSamples ... from `ambient`. The set
// layer's own rays of sample i are setRays ... of `setLight` and `setAmbient`, from
// i * setRays: stratified over all the pixel's spp * setRays.
struct LightSamplers {
  LightSamplers(uint32_t spp, uint32_t aoPerSample, uint32_t setRaysPerSample = 1)
      : light(CmjTable::of(spp)), ambient(CmjTable::of(spp * aoPerSample)),
        setLight(CmjTable::of(spp * setRaysPerSample)), aoSamples(aoPerSample), setRays(setRaysPerSample) {}
  std::shared_ptr<const CmjTable> light, ambient, setLight;
  uint32_t aoSamples, setRays;
};

// Inline, written straight into the caller's ray: built out of line and copied, a film ray
// stalled on the copy (its fields stored one by one, then loaded 16 bytes at a time).
inline RTCRay makeRay(glm::vec3 org, glm::vec3 dir, float tfar) {
  RTCRay r;
  r.org_x = org.x, r.org_y = org.y, r.org_z = org.z, r.tnear = 0.0f;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z, r.time = 0.0f;
  r.tfar = tfar, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
  return r;
}

// The functions below run for every sample, once per lane of the tile's SIMD loops
// (render/tile_lanes.h) and one by one for the set layer. They have no branches, only
// selects, so a loop over hits vectorizes, and a lane computes what one call computes, bit
// for bit: the layer and the tile loops light a point alike.

// An orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited").
inline void orthonormalBasis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// A point on the disc of a sphere light (centre, radius > 0) as seen from p, uniform over
// the disc: the disc's basis (t, b) faces p, and a point that sends many rays to the light
// makes it once for all of them (the set layer's own rays).
inline glm::vec3 pointOnDisc(glm::vec3 centre, float radius, glm::vec3 t, glm::vec3 b, glm::vec2 disc) {
  return centre + radius * (disc.x * t + disc.y * b);
}

inline glm::vec3 pointOnSphereLight(glm::vec3 centre, float radius, glm::vec3 p, glm::vec2 disc) {
  glm::vec3 t, b;
  orthonormalBasis(glm::normalize(centre - p), t, b);
  return pointOnDisc(centre, radius, t, b, disc);
}

inline glm::vec3 pointOnLight(const RenderLight& l, glm::vec3 p, glm::vec2 disc) {
  return l.radius > 0.0f ? pointOnSphereLight(l.position, l.radius, p, disc) : l.position;
}

// An ambient-occlusion direction: Malley's method lifts a point of the unit disc to the
// hemisphere of the shading normal n, cosine-distributed; one that dips below the surface
// (n and the geometric normal g disagree) is mirrored back above it.
inline glm::vec3 ambientDirection(glm::vec2 disc, glm::vec3 n, glm::vec3 g) {
  glm::vec3 t, b;
  orthonormalBasis(n, t, b);
  const glm::vec3 d = disc.x * t + disc.y * b + std::sqrt(std::max(0.0f, 1.0f - disc.x * disc.x - disc.y * disc.y)) * n;
  const float below = glm::dot(g, d);
  const glm::vec3 mirrored = d - 2.0f * below * g;  // glm::reflect(d, g)
  return {below <= 0.0f ? mirrored.x : d.x, below <= 0.0f ? mirrored.y : d.y, below <= 0.0f ? mirrored.z : d.z};
}

// Turns the geometric normal g toward the viewer and the shading normal n to g's side, and
// returns the point just off the surface at p where occlusion rays start.
inline glm::vec3 faceViewer(glm::vec3 p, glm::vec3& n, glm::vec3& g, glm::vec3 toViewer) {
  g *= glm::dot(g, toViewer) < 0.0f ? -1.0f : 1.0f;
  n *= glm::dot(n, g) < 0.0f ? -1.0f : 1.0f;
  return p + 2e-4f * g;
}

inline glm::vec3 prepareHit(SurfaceHit& hit, glm::vec3 toViewer) {
  return faceViewer(hit.position, hit.normal, hit.geometric, toViewer);
}

// Writes the occlusion rays of a pixel's sample `i` at the hit to `rays`: one to each light
// of `shadowLights` (its sampled point to `lightPoints`), then the ambient rays; returns how
// many. The caller sizes both arrays once per tile, so no ray pays for a vector's growth.
size_t writeOcclusionRays(const SurfaceHit& hit, glm::vec3 origin, const LightRig& lights,
                          const std::vector<size_t>& shadowLights, const LightPatterns& patterns,
                          const LightSamplers& samplers, uint32_t i, float aoDistance, RTCRay* rays,
                          glm::vec3* lightPoints);

// The surface's diffuse colour at the hit (a check's print darkens it).
glm::vec3 albedoAt(const SurfaceHit& hit);

// The radiance a light (irradiance at reference distance^2) adds at p from its point
// `target` when nothing blocks it.
inline glm::vec3 lightTerm(glm::vec3 irradiance, float referenceDistance2, glm::vec3 p, glm::vec3 n, glm::vec3 toViewer,
                           glm::vec3 albedo, const Reflectance& r, glm::vec3 target) {
  const glm::vec3 d = target - p;
  const float inverse = 1.0f / std::sqrt(std::max(glm::dot(d, d), 1e-4f));
  const glm::vec3 e = irradiance * (referenceDistance2 * inverse * inverse);
  return e * reflectLight(r, albedo, n, toViewer, d * inverse);
}

inline glm::vec3 lightTerm(const RenderLight& light, const SurfaceHit& hit, glm::vec3 albedo, glm::vec3 toViewer,
                           glm::vec3 target) {
  return lightTerm(light.irradiance, light.referenceDistance2, hit.position, hit.normal, toViewer, albedo,
                   Reflectance::of(*hit.material), target);
}

// Whether `light` shines on the hit at all (the rim lights the figures only).
inline bool lights(const RenderLight& light, const SurfaceHit& hit) { return hit.figure || !light.figuresOnly; }

// The indices of the lights that cast shadows, in rig order.
std::vector<size_t> shadowLightsOf(const LightRig& rig);

}  // namespace animconv::render
