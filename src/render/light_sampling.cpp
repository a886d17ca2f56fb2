#include "render/light_sampling.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "render/sampler.h"
#include "render/shading.h"

namespace animconv::render {

namespace {

// An orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited").
void basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// Malley's method: a point of the unit disc lifted to the hemisphere of n is cosine-distributed.
glm::vec3 cosineHemisphere(glm::vec2 disc, glm::vec3 n) {
  glm::vec3 t, b;
  basis(n, t, b);
  return disc.x * t + disc.y * b + std::sqrt(std::max(0.0f, 1.0f - disc.x * disc.x - disc.y * disc.y)) * n;
}

// A point on the disc of a sphere light as seen from p (uniform over the disc).
glm::vec3 pointOnLight(const RenderLight& l, glm::vec3 p, glm::vec2 disc) {
  if (l.radius <= 0.0f) return l.position;
  glm::vec3 t, b;
  basis(glm::normalize(l.position - p), t, b);
  return l.position + l.radius * (disc.x * t + disc.y * b);
}

}  // namespace

LightPatterns lightPatterns(uint64_t key, size_t shadowLights) {
  LightPatterns p;
  p.ambient = pixelPattern(key, kAmbientDimension);
  for (size_t l = 0; l < shadowLights; ++l) p.light[l] = pixelPattern(key, kLightDimension + static_cast<uint32_t>(l));
  return p;
}

RTCRay makeRay(glm::vec3 org, glm::vec3 dir, float tfar) {
  RTCRay r;
  r.org_x = org.x, r.org_y = org.y, r.org_z = org.z, r.tnear = 0.0f;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z, r.time = 0.0f;
  r.tfar = tfar, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
  return r;
}

glm::vec3 prepareHit(SurfaceHit& hit, glm::vec3 toViewer) {
  if (glm::dot(hit.geometric, toViewer) < 0) hit.geometric = -hit.geometric;
  if (glm::dot(hit.normal, hit.geometric) < 0) hit.normal = -hit.normal;
  return hit.position + 2e-4f * hit.geometric;
}

size_t writeOcclusionRays(const SurfaceHit& hit, glm::vec3 origin, const LightRig& rig,
                          const std::vector<size_t>& shadowLights, const LightPatterns& patterns,
                          const LightSamplers& samplers, uint32_t i, float aoDistance, RTCRay* rays,
                          glm::vec3* lightPoints) {
  size_t n = 0;
  for (size_t l = 0; l < shadowLights.size(); ++l) {
    const glm::vec3 target = pointOnLight(rig.lights[shadowLights[l]], hit.position, samplers.light->disc(i, patterns.light[l]));
    lightPoints[l] = target;
    // Embree takes the direction as it is: the segment to the light is t in [0, 0.999] along
    // target - origin, with no square root or division to make it unit.
    rays[n++] = makeRay(origin, target - origin, 0.999f);
  }
  const uint32_t ao = samplers.aoSamples;
  for (uint32_t a = 0; a < ao; ++a) {
    glm::vec3 d = cosineHemisphere(samplers.ambient->disc(i * ao + a, patterns.ambient), hit.normal);
    if (glm::dot(d, hit.geometric) <= 0.0f) d = glm::reflect(d, hit.geometric);
    rays[n++] = makeRay(origin, d, aoDistance);
  }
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
