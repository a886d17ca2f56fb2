#include "render/integrator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>

#include "render/sampler.h"
#include "render/shading.h"

namespace animconv::render {

namespace {

constexpr int kTile = 16;
constexpr float kPi = 3.14159265358979f;
constexpr uint32_t kFilmDimension = 0, kAmbientDimension = 1, kLightDimension = 2;

RTCRay makeRay(glm::vec3 org, glm::vec3 dir, float tfar) {
  RTCRay r;
  r.org_x = org.x, r.org_y = org.y, r.org_z = org.z, r.tnear = 0.0f;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z, r.time = 0.0f;
  r.tfar = tfar, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
  return r;
}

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

struct ShadePoint {
  SurfaceHit hit;
  glm::vec3 toViewer{0.0f};
  uint32_t firstOcclusion = 0;      // its shadow rays, then its ambient rays, in the tile's stream
  size_t lightPoints = 0;            // its sampled light positions in lightTargets
};

// A worker's buffers, kept from tile to tile: allocating them per tile cost more page faults
// than the shading itself.
struct TileScratch {
  std::vector<RTCRayHit> primary;
  std::vector<ShadePoint> points;
  std::vector<glm::vec3> lightTargets;
  std::vector<RTCRay> occlusion;
};

class TileRenderer {
 public:
  TileRenderer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
               const FrameSettings& s, int64_t frame)
      : scene_(scene), camera_(camera), lights_(lights), s_(s), frame_(frame) {
    for (size_t i = 0; i < lights.lights.size(); ++i)
      if (lights.lights[i].castsShadow) shadowLights_.push_back(i);
  }

  void render(int x0, int y0, int x1, int y1, float* out, RayCounts* counts, RayLog* log) const {
    // A context per call: Embree keeps the instance stack of a traversal in it.
    RTCIntersectContext coherent, incoherent;
    rtcInitIntersectContext(&coherent);
    coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcInitIntersectContext(&incoherent);
    incoherent.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    const auto spp = static_cast<uint32_t>(s_.spp);
    const size_t n = static_cast<size_t>((x1 - x0) * (y1 - y0)) * spp;
    thread_local TileScratch scratch;
    auto& primary = scratch.primary;
    primary.resize(n);
    size_t k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint32_t pattern = pixelPattern(s_.seed, frame_, x, y, kFilmDimension);
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          const glm::vec2 u = cmjSample(i, spp, pattern);
          const glm::vec3 dir = camera_.direction((static_cast<float>(x) + u.x) / static_cast<float>(s_.width),
                                                  (static_cast<float>(y) + u.y) / static_cast<float>(s_.height));
          primary[k].ray = makeRay(camera_.eye, dir, 1e30f);
          primary[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
          primary[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
      }
    if (log) record(log->primary, primary, log->mutex);
    if (s_.rayStreams) {
      rtcIntersect1M(scene_.scene(), &coherent, primary.data(),
                     static_cast<unsigned>(n), sizeof(RTCRayHit));
    } else {
      for (auto& rh : primary) rtcIntersect1(scene_.scene(), &coherent, &rh);
    }

    // Surfaces, and the occlusion rays they need: to the key light's disc, and around them.
    auto& points = scratch.points;
    auto& lightTargets = scratch.lightTargets;
    auto& occlusion = scratch.occlusion;
    points.resize(n);
    lightTargets.clear();
    occlusion.clear();
    occlusion.reserve(n * (shadowLights_.size() + static_cast<size_t>(s_.aoSamples)));
    lightTargets.reserve(n * shadowLights_.size());
    k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint32_t ambientPattern = pixelPattern(s_.seed, frame_, x, y, kAmbientDimension);
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          if (primary[k].hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
          ShadePoint& sp = points[k];
          sp.hit = scene_.surface(primary[k]);
          sp.toViewer = -glm::vec3(primary[k].ray.dir_x, primary[k].ray.dir_y, primary[k].ray.dir_z);
          if (glm::dot(sp.hit.geometric, sp.toViewer) < 0) sp.hit.geometric = -sp.hit.geometric;
          if (glm::dot(sp.hit.normal, sp.hit.geometric) < 0) sp.hit.normal = -sp.hit.normal;
          const glm::vec3 origin = sp.hit.position + 2e-4f * sp.hit.geometric;
          sp.firstOcclusion = static_cast<uint32_t>(occlusion.size());
          sp.lightPoints = lightTargets.size();
          for (size_t l = 0; l < shadowLights_.size(); ++l) {
            const RenderLight& light = lights_.lights[shadowLights_[l]];
            const uint32_t pattern = pixelPattern(s_.seed, frame_, x, y, kLightDimension + static_cast<uint32_t>(l));
            const glm::vec3 target = pointOnLight(light, sp.hit.position, cmjSample(i, spp, pattern));
            lightTargets.push_back(target);
            const glm::vec3 d = target - origin;
            const float dist = glm::length(d);
            occlusion.push_back(makeRay(origin, d / dist, dist * 0.999f));
          }
          const auto ao = static_cast<uint32_t>(s_.aoSamples);
          for (uint32_t a = 0; a < ao; ++a) {
            glm::vec3 d = cosineHemisphere(cmjSample(i * ao + a, spp * ao, ambientPattern), sp.hit.normal);
            if (glm::dot(d, sp.hit.geometric) <= 0.0f) d = glm::reflect(d, sp.hit.geometric);
            occlusion.push_back(makeRay(origin, d, s_.aoDistance));
          }
        }
      }
    if (log) record(log->occlusion, occlusion, log->mutex);
    if (s_.rayStreams) {
      rtcOccluded1M(scene_.scene(), &incoherent, occlusion.data(),
                    static_cast<unsigned>(occlusion.size()), sizeof(RTCRay));
    } else {
      for (auto& r : occlusion) rtcOccluded1(scene_.scene(), &incoherent, &r);
    }
    if (counts) {
      counts->primary += n;
      counts->occlusion += occlusion.size();
    }

    k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        glm::vec3 sum(0.0f);
        for (uint32_t i = 0; i < spp; ++i, ++k)
          sum += primary[k].hit.geomID == RTC_INVALID_GEOMETRY_ID
                     ? background(glm::vec3(primary[k].ray.dir_x, primary[k].ray.dir_y, primary[k].ray.dir_z))
                     : shade(points[k], occlusion, lightTargets);
        const glm::vec3 c = sum / static_cast<float>(spp);
        float* px = out + 3 * (static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x));
        px[0] = c.x, px[1] = c.y, px[2] = c.z;
      }
  }

 private:
  template <typename R>
  static void record(std::vector<RTCRay>& into, const std::vector<R>& rays, std::mutex& m) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& r : rays) {
      if constexpr (std::is_same_v<R, RTCRayHit>) into.push_back(r.ray);
      else into.push_back(r);
    }
  }

  static bool occluded(const RTCRay& r) { return r.tfar < 0.0f; }  // Embree sets -inf on a hit

  glm::vec3 shade(const ShadePoint& sp, const std::vector<RTCRay>& occlusion,
                  const std::vector<glm::vec3>& lightTargets) const {
    const Material& m = *sp.hit.material;
    glm::vec3 albedo = m.albedo;
    if (m.checkPattern > 0) albedo *= checkPrint(sp.hit.uvw);
    const glm::vec3 n = sp.hit.normal, p = sp.hit.position;
    uint32_t next = sp.firstOcclusion;
    size_t shadowed = 0;
    glm::vec3 radiance(0.0f);
    for (const RenderLight& light : lights_.lights) {
      if (light.figuresOnly && !sp.hit.figure) continue;
      float visible = 1.0f;
      glm::vec3 target = light.position;
      if (light.castsShadow) {
        visible = occluded(occlusion[next++]) ? 0.0f : 1.0f;
        target = lightTargets[sp.lightPoints + shadowed++];
      }
      if (visible == 0.0f) continue;
      const glm::vec3 d = target - p;
      const float d2 = std::max(glm::dot(d, d), 1e-4f);
      const glm::vec3 e = light.irradiance * (light.referenceDistance2 / d2);
      radiance += e * reflectLight(m, albedo, n, sp.toViewer, d / std::sqrt(d2));
    }
    float open = 0.0f;
    for (int a = 0; a < s_.aoSamples; ++a) open += occluded(occlusion[next++]) ? 0.0f : 1.0f;
    radiance += lights_.ambient * albedo * (open / static_cast<float>(std::max(s_.aoSamples, 1)));
    return radiance;
  }

  const RenderScene& scene_;
  const CameraRig& camera_;
  const LightRig& lights_;
  const FrameSettings& s_;
  int64_t frame_;
  std::vector<size_t> shadowLights_;
};

}  // namespace

Image renderFrame(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
                  const FrameSettings& settings, int64_t frame, RayCounts* counts, RayLog* log) {
  Image image;
  image.width = settings.width;
  image.height = settings.height;
  image.rgb.assign(static_cast<size_t>(settings.width) * static_cast<size_t>(settings.height) * 3, 0.0f);
  const TileRenderer tiles(scene, camera, lights, settings, frame);
  const int tx = (settings.width + kTile - 1) / kTile, ty = (settings.height + kTile - 1) / kTile;
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty, 1), [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t != r.end(); ++t) {
      const int x0 = (t % tx) * kTile, y0 = (t / tx) * kTile;
      tiles.render(x0, y0, std::min(x0 + kTile, settings.width), std::min(y0 + kTile, settings.height),
                   image.rgb.data(), counts, log);
    }
  });
  return image;
}

}  // namespace animconv::render
