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

constexpr float kPi = 3.14159265358979f;

// An orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited").
void basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

glm::vec3 cosineHemisphere(glm::vec2 u, glm::vec3 n) {
  const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  glm::vec3 t, b;
  basis(n, t, b);
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1.0f - u.x)) * n);
}

// A point on the disc of a sphere light as seen from p (uniform over the disc).
glm::vec3 pointOnLight(const RenderLight& l, glm::vec3 p, glm::vec2 u) {
  if (l.radius <= 0.0f) return l.position;
  glm::vec3 t, b;
  basis(glm::normalize(l.position - p), t, b);
  const float r = l.radius * std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  return l.position + r * (std::cos(phi) * t + std::sin(phi) * b);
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

void appendOcclusionRays(const SurfaceHit& hit, glm::vec3 origin, const LightRig& rig,
                         const std::vector<size_t>& shadowLights, const LightPatterns& patterns,
                         uint32_t i, uint32_t spp, int aoSamples, float aoDistance,
                         std::vector<RTCRay>& rays, std::vector<glm::vec3>& lightPoints) {
  for (size_t l = 0; l < shadowLights.size(); ++l) {
    const glm::vec3 target = pointOnLight(rig.lights[shadowLights[l]], hit.position, cmjSample(i, spp, patterns.light[l]));
    lightPoints.push_back(target);
    const glm::vec3 d = target - origin;
    const float dist = glm::length(d);
    rays.push_back(makeRay(origin, d / dist, dist * 0.999f));
  }
  const auto ao = static_cast<uint32_t>(aoSamples);
  for (uint32_t a = 0; a < ao; ++a) {
    glm::vec3 d = cosineHemisphere(cmjSample(i * ao + a, spp * ao, patterns.ambient), hit.normal);
    if (glm::dot(d, hit.geometric) <= 0.0f) d = glm::reflect(d, hit.geometric);
    rays.push_back(makeRay(origin, d, aoDistance));
  }
}

glm::vec3 albedoAt(const SurfaceHit& hit) {
  const Material& m = *hit.material;
  return m.checkPattern > 0 ? m.albedo * checkPrint(hit.uvw) : m.albedo;
}

glm::vec3 lightTerm(const RenderLight& light, const SurfaceHit& hit, glm::vec3 albedo, glm::vec3 toViewer,
                    glm::vec3 target) {
  const glm::vec3 d = target - hit.position;
  const float d2 = std::max(glm::dot(d, d), 1e-4f);
  const glm::vec3 e = light.irradiance * (light.referenceDistance2 / d2);
  return e * reflectLight(*hit.material, albedo, hit.normal, toViewer, d / std::sqrt(d2));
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
