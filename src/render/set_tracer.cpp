#include "render/set_tracer.h"

#include <limits>

#include "render/integrator.h"
#include "render/ray_packets.h"
#include "render/sampler.h"

namespace animconv::render {

SetTracer::SetTracer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights, const FrameSettings& s,
                     const std::vector<Box>& figureSpace)
    : scene_(scene), camera_(camera), rig_(lights), figureSpace_(figureSpace), shadowLights_(shadowLightsOf(lights)),
      width_(s.width), height_(s.height), spp_(static_cast<uint32_t>(s.spp)), still_(s.stillSamples()),
      aoSamples_(static_cast<size_t>(s.aoSamples)), aoDistance_(s.aoDistance),
      packetWidth_(nativePacketWidth(scene.device())), film_(CmjTable::of(spp_)), stillFilm_(CmjTable::of(still_)),
      samplers_(spp_, static_cast<uint32_t>(s.aoSamples), s.setRaysPerSample()),
      stillSamplers_(still_, 1, s.setRaysPerSample()), seed_(s.seed) {
  rtcInitIntersectContext(&ctx_);
  ctx_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  // Incoherent, as the tiles' occlusion packets go: 16-wide packets with the coherent flag
  // slowed down by orders of magnitude once the device had traced ray streams.
  rtcInitIntersectContext(&occlusionCtx_);
  occlusionCtx_.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  const size_t hits = still_ + spp_;
  film_rays_.resize(hits), hits_.resize(hits), sawSet_.resize(hits), light_.resize(hits);
  lightPoints_.resize(shadowLights_.size());
}

void SetTracer::traceFilm(int x, int y, const CmjTable& film, uint32_t pattern, uint32_t count, size_t first) {
  for (uint32_t i = 0; i < count; ++i) {
    RTCRayHit& rh = film_rays_[first + i];
    rh.ray = makeRay(camera_.eye, camera_.direction(x, y, film.square(i, pattern), width_, height_),
                     std::numeric_limits<float>::infinity());
    rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect1M(scene_.setScene(), &ctx_, &film_rays_[first], count, sizeof(RTCRayHit));
  for (size_t h = first; h < first + count; ++h) {
    const RTCRayHit& rh = film_rays_[h];
    const glm::vec3 dir(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    sawSet_[h] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    if (!sawSet_[h]) {
      light_[h] = background(dir);
      continue;
    }
    Hit& hit = hits_[h];
    hit.surface = scene_.surface(rh);
    hit.toViewer = -dir;
    hit.origin = prepareHit(hit.surface, hit.toViewer);
    hit.albedo = albedoAt(hit.surface);
    light_[h] = glm::vec3(0.0f);
    for (const RenderLight& light : rig_.lights)
      if (!light.castsShadow && lights(light, hit.surface))
        light_[h] += lightTerm(light, hit.surface, hit.albedo, hit.toViewer, light.position);
  }
}

void SetTracer::queueOwnRays(size_t h, uint32_t i, const LightSamplers& samplers, const LightPatterns& patterns) {
  const Hit& hit = hits_[h];
  const uint32_t n = samplers.setRays;
  const CmjTable& table = *samplers.setLight;
  const float share = 1.0f / static_cast<float>(n);
  const Reflectance reflectance = Reflectance::of(*hit.surface.material);
  for (size_t l = 0; l < shadowLights_.size(); ++l) {
    const RenderLight& light = rig_.lights[shadowLights_[l]];
    if (!lights(light, hit.surface)) continue;
    // pointOnLight's disc, faced toward the hit once for its n rays.
    glm::vec3 t(0.0f), b(0.0f);
    if (light.radius > 0.0f) orthonormalBasis(glm::normalize(light.position - hit.surface.position), t, b);
    for (uint32_t r = 0; r < n; ++r) {
      const glm::vec2 disc = table.disc(i * n + r, patterns.light[l]);
      const glm::vec3 target = light.radius > 0.0f ? pointOnDisc(light.position, light.radius, t, b, disc) : light.position;
      rays_.push_back(makeRay(hit.origin, target - hit.origin, kShadowRayReach));
      own_.push_back({static_cast<uint32_t>(h), -1,
                      lightTerm(light.irradiance, light.referenceDistance2, hit.surface.position, hit.surface.normal,
                                hit.toViewer, hit.albedo, reflectance, target) *
                          share});
    }
  }
  const glm::vec3 sky = rig_.ambient * hit.albedo * share;
  for (uint32_t r = 0; r < n; ++r) {
    const glm::vec2 disc = table.disc(i * n + r, patterns.ambient);
    rays_.push_back(makeRay(hit.origin, ambientDirection(disc, hit.surface.normal, hit.surface.geometric), aoDistance_));
    own_.push_back({static_cast<uint32_t>(h), -1, sky});
  }
}

void SetTracer::trace(int x, int y, StillPixel* pixel, SetSample* samples, SetRay* rays) {
  const uint64_t key = pixelKey(seed_, kStillFrame, x, y);
  const size_t lightCount = shadowLights_.size();
  if (pixel) traceFilm(x, y, *stillFilm_, pixelPattern(key, kStillFilmDimension), still_, 0);
  traceFilm(x, y, *film_, pixelPattern(key, kFilmDimension), spp_, still_);
  rays_.clear(), own_.clear();
  const LightPatterns own = setLightPatterns(key, lightCount);
  for (uint32_t i = 0; i < still_ && pixel; ++i)
    if (sawSet_[i]) queueOwnRays(i, i, stillSamplers_, own);
  for (uint32_t i = 0; i < spp_ && pixel; ++i)
    if (sawSet_[still_ + i]) queueOwnRays(still_ + i, i, samplers_, own);

  // Each sample's rays that the frames ask again, with the light each carries if open; only
  // those that some figure's box comes near in these frames are traced here.
  const LightPatterns patterns = lightPatterns(key, lightCount);
  const size_t perSample = raysPerSample();
  std::vector<RTCRay>& occlusion = occlusion_;
  occlusion.resize(perSample);
  for (uint32_t i = 0; i < spp_; ++i) {
    const size_t h = still_ + i;
    SetRay* r = rays + i * perSample;
    for (size_t j = 0; j < perSample; ++j) r[j] = {};
    if (!sawSet_[h]) continue;
    const Hit& hit = hits_[h];
    writeOcclusionRays(hit.surface, hit.origin, rig_, shadowLights_, patterns, samplers_, i, aoDistance_,
                       occlusion.data(), lightPoints_.data());
    for (size_t j = 0; j < perSample; ++j) {
      r[j].dir = {occlusion[j].dir_x, occlusion[j].dir_y, occlusion[j].dir_z};
      if (!segmentMeetsAny(figureSpace_, hit.origin, r[j].dir, occlusion[j].tfar)) continue;
      glm::vec3 radiance(0.0f);
      if (j < lightCount) {
        const RenderLight& light = rig_.lights[shadowLights_[j]];
        if (lights(light, hit.surface)) radiance = lightTerm(light, hit.surface, hit.albedo, hit.toViewer, lightPoints_[j]);
      } else {
        radiance = rig_.ambient * hit.albedo / static_cast<float>(aoSamples_);
      }
      if (radiance == glm::vec3(0.0f)) continue;
      rays_.push_back(occlusion[j]);
      own_.push_back({static_cast<uint32_t>(h), static_cast<int32_t>(i * perSample + j), radiance});
    }
  }

  occludePackets(scene_.setScene(), occlusionCtx_, rays_.data(), rays_.size(), packetWidth_);
  for (size_t r = 0; r < rays_.size(); ++r) {
    if (rays_[r].tfar < 0.0f) continue;  // the set blocks it
    const Own& o = own_[r];
    if (o.slot < 0) light_[o.hit] += o.radiance;
    else rays[o.slot].radiance = o.radiance;
  }

  if (pixel) {
    *pixel = {};
    for (uint32_t i = 0; i < still_; ++i) {
      pixel->light += light_[i];
      pixel->normal += sawSet_[i] ? hits_[i].surface.normal : glm::vec3(0.0f);
      pixel->depth += sawSet_[i] ? std::min(film_rays_[i].ray.tfar, kBackgroundDepth) : kBackgroundDepth;
    }
    const float toMean = 1.0f / static_cast<float>(still_);
    pixel->light *= toMean, pixel->normal *= toMean, pixel->depth *= toMean;
  }
  for (uint32_t i = 0; i < spp_; ++i) {
    const size_t h = still_ + i;
    SetSample& s = samples[i];
    s.distance = sawSet_[h] ? film_rays_[h].ray.tfar : std::numeric_limits<float>::infinity();
    if (pixel) s.light = light_[h];
    s.origin = hits_[h].origin;
    s.reachable = false;
    const SetRay* r = rays + i * perSample;
    for (size_t j = 0; j < perSample && sawSet_[h]; ++j) s.reachable = s.reachable || r[j].radiance != glm::vec3(0.0f);
  }
}

}  // namespace animconv::render
