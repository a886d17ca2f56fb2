#include "render/light_sampling.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "render/sampler.h"
#include "render/shading.h"

namespace animconv::render {


LightPatterns lightPatterns(uint64_t key, size_t shadowLights) {
  LightPatterns p;
  p.ambient = pixelPattern(key, kAmbientDimension);
  for (size_t l = 0; l < shadowLights; ++l) p.light[l] = pixelPattern(key, kLightDimension + static_cast<uint32_t>(l));
  return p;
}

LightPatterns setLightPatterns(uint64_t key, size_t shadowLights) {
  LightPatterns p;
  p.ambient = pixelPattern(key, kSetAmbientDimension);
  for (size_t l = 0; l < shadowLights; ++l) p.light[l] = pixelPattern(key, kSetLightDimension + static_cast<uint32_t>(l));
  return p;
}

size_t writeOcclusionRays(const SurfaceHit& hit, glm::vec3 origin, const LightRig& rig,
                          const std::vector<size_t>& shadowLights, const LightPatterns& patterns,
                          const LightSamplers& samplers, uint32_t i, float aoDistance, RTCRay* rays,
                          glm::vec3* lightPoints) {
  size_t n = 0;
  for (size_t l = 0; l < shadowLights.size(); ++l) {
    const glm::vec3 target = pointOnLight(rig.lights[shadowLights[l]], hit.position, samplers.light->disc(i, patterns.light[l]));
    lightPoints[l] = target;
    // Embree takes the direction as it is: the segment to the light is t in
    // [0, kShadowRayReach] along target - origin, with no square root or division to make it unit.
    rays[n++] = makeRay(origin, target - origin, kShadowRayReach);
  }
  const uint32_t ao = samplers.aoSamples;
  for (uint32_t a = 0; a < ao; ++a)
    rays[n++] = makeRay(origin, ambientDirection(samplers.ambient->disc(i * ao + a, patterns.ambient), hit.normal, hit.geometric),
                        aoDistance);
  return n;
}

glm::vec3 albedoAt(const SurfaceHit& hit) {
  const Material& m = *hit.material;
  return m.checkPattern > 0 ? m.albedo * checkPrint(hit.uvw) : m.albedo;
}

std::vector<size_t> shadowLightsOf(const LightRig& rig) {
  std::vector<size_t> out;
  for (size_t i = 0; i < rig.lights.size(); ++i)
    if (rig.lights[i].castsShadow) out.push_back(i);
  if (out.size() > kMaxShadowLights)
    throw InputError(fmt::format("the stage has {} key lights; at most {} cast shadows", out.size(), kMaxShadowLights));
  return out;
}

}  // namespace animconv::render
