#include "render/integrator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <type_traits>

#include <glm/geometric.hpp>

#include "render/light_sampling.h"
#include "render/ray_packets.h"
#include "render/sampler.h"
#include "render/set_layer.h"
#include "render/shading.h"

namespace animconv::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct ShadePoint {
  SurfaceHit hit;
  glm::vec3 toViewer{0.0f};
  uint32_t firstOcclusion = 0;  // its shadow rays, then its ambient rays, in the tile's stream
  size_t lightPoints = 0;       // its sampled light positions in lightPoints
};

// A set sample's occlusion ray, traced against the figures only: which sample it lights.
struct SetRay {
  size_t sample;
  glm::vec3 radiance;
};

// A worker's buffers, kept from tile to tile: allocating them per tile cost more page faults
// than the shading itself.
struct TileScratch {
  std::vector<RTCRayHit> primary;       // the film rays Embree traces (grown, never shrunk)
  std::vector<ShadePoint> points;
  std::vector<glm::vec3> lightPoints;
  std::vector<RTCRay> occlusion;        // against the whole scene
  std::vector<RTCRay> setOcclusion;     // set samples' rays, against the figures alone
  std::vector<SetRay> setRays;
  std::vector<glm::vec3> setLight;      // per sample: what the set layer says reaches it
  std::vector<uint32_t> filmRay;        // per sample: its ray in `primary`, or kNotTraced
};

constexpr uint32_t kNotTraced = 0xFFFFFFFFu;  // a film ray that passes no figure

bool occluded(const RTCRay& r) { return r.tfar < 0.0f; }  // Embree sets -inf on a hit
bool hitSomething(const RTCRayHit& rh) { return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID; }

class TileRenderer {
 public:
  TileRenderer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
               const FrameSettings& s, int64_t frame, const SetLayer* layer)
      : scene_(scene), camera_(camera), lights_(lights), s_(s), frame_(frame), layer_(layer),
        shadowLights_(shadowLightsOf(lights)), filmSamples_(CmjTable::of(static_cast<uint32_t>(s.spp))),
        lightSamplers_(static_cast<uint32_t>(s.spp), static_cast<uint32_t>(s.aoSamples)),
        packetWidth_(nativePacketWidth(scene.device())),
        figureReach_(layer ? layer->figures(scene.figureBoxes()) : SetLayer::FigureReach{}) {}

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

    // Film rays. With the set layer only the figures are traced, up to the set, and only the
    // rays that pass through a figure's box go to Embree at all; the others see the set. The
    // layer's tile test (SetLayer::reach) spares the box tests where no figure is near.
    auto& primary = scratch.primary;
    auto& filmRay = scratch.filmRay;
    if (primary.size() < n) primary.resize(n);
    filmRay.resize(n);
    size_t traced = 0, k = 0;
    const auto& boxes = scene_.figureBoxes();
    const SetLayer::TileReach reach = layer_ ? layer_->reach(figureReach_, x0, y0, x1, y1) : SetLayer::TileReach{};
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint32_t film = layer_ ? 0 : pixelPattern(pixelKey(s_.seed, kStillFrame, x, y), kFilmDimension);
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          glm::vec3 dir;
          float tfar = kInfinity;
          if (layer_) {
            if (!reach.film) {  // the tile is clear of every figure's outline
              filmRay[k] = kNotTraced;
              continue;
            }
            const SetLayer::Sample& still = layer_->sample(sampleIndex(x, y, i));
            dir = still.dir, tfar = still.distance;
            if (!segmentMeetsAny(boxes, camera_.eye, dir, tfar)) {
              filmRay[k] = kNotTraced;
              continue;
            }
          } else {
            dir = camera_.direction(x, y, filmSamples_->square(i, film), s_.width, s_.height);
          }
          filmRay[k] = static_cast<uint32_t>(traced);
          RTCRayHit& rh = primary[traced++];
          rh.ray = makeRay(camera_.eye, dir, tfar);
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
      }
    if (log) record(log->primary, primary.data(), traced, log->mutex);
    trace(layer_ ? scene_.figureScene() : scene_.scene(), coherent, primary.data(), traced);

    // Occlusion rays: a surface hit here sends its own; a set sample behind no figure sends
    // the rays the set left unblocked, to learn which ones a figure blocks now.
    auto& points = scratch.points;
    auto& lightPoints = scratch.lightPoints;
    auto& occlusion = scratch.occlusion;
    if (points.size() < n) points.resize(n);
    const size_t raysPerSample = shadowLights_.size() + static_cast<size_t>(s_.aoSamples);
    if (occlusion.size() < n * raysPerSample) occlusion.resize(n * raysPerSample);
    if (lightPoints.size() < n * shadowLights_.size()) lightPoints.resize(n * shadowLights_.size());
    size_t rays = 0, lit = 0;  // of occlusion and lightPoints, written so far
    scratch.setOcclusion.clear();
    scratch.setRays.clear();
    if (scratch.setLight.size() < n) scratch.setLight.resize(n);
    k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        // Drawn only when a sample of the pixel needs them: most pixels see the set or a figure.
        LightPatterns moving, still;
        bool haveMoving = false, haveStill = false;
        auto patternsFor = [&](bool figure) -> const LightPatterns& {
          if (figure && !haveMoving) moving = lightPatterns(pixelKey(s_.seed, frame_, x, y), shadowLights_.size()), haveMoving = true;
          if (!figure && !haveStill) still = lightPatterns(pixelKey(s_.seed, kStillFrame, x, y), shadowLights_.size()), haveStill = true;
          return figure ? moving : still;
        };
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          const RTCRayHit* rh = filmRay[k] == kNotTraced ? nullptr : &primary[filmRay[k]];
          if (rh && hitSomething(*rh)) {
            ShadePoint& sp = points[k];
            sp.hit = scene_.surface(*rh);
            sp.toViewer = -glm::vec3(rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z);
            const glm::vec3 origin = prepareHit(sp.hit, sp.toViewer);
            sp.firstOcclusion = static_cast<uint32_t>(rays);
            sp.lightPoints = lit;
            rays += writeOcclusionRays(sp.hit, origin, lights_, shadowLights_, patternsFor(sp.hit.figure),
                                       lightSamplers_, i, s_.aoDistance, &occlusion[rays], &lightPoints[lit]);
            lit += shadowLights_.size();
          } else if (layer_) {
            addSetRays(k, sampleIndex(x, y, i), reach, scratch);
          }
        }
      }
    if (log) record(log->occlusion, occlusion.data(), rays, log->mutex);
    occlude(scene_.scene(), incoherent, occlusion.data(), rays);
    occlude(scene_.figureScene(), incoherent, scratch.setOcclusion.data(), scratch.setOcclusion.size());
    for (size_t r = 0; r < scratch.setRays.size(); ++r)
      if (!occluded(scratch.setOcclusion[r])) scratch.setLight[scratch.setRays[r].sample] += scratch.setRays[r].radiance;
    if (counts) {
      counts->primary += traced;
      counts->occlusion += rays + scratch.setOcclusion.size();
    }

    k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        glm::vec3 sum(0.0f);
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          const RTCRayHit* rh = filmRay[k] == kNotTraced ? nullptr : &primary[filmRay[k]];
          if (rh && hitSomething(*rh)) sum += shade(points[k], occlusion, lightPoints);
          else if (layer_) sum += scratch.setLight[k];
          else sum += background(glm::vec3(rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z));
        }
        const glm::vec3 c = sum / static_cast<float>(spp);
        float* px = out + 3 * (static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x));
        px[0] = c.x, px[1] = c.y, px[2] = c.z;
      }
  }

 private:
  size_t sampleIndex(int x, int y, uint32_t i) const {
    return (static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x)) * static_cast<size_t>(s_.spp) + i;
  }

  // Tile sample k sees the set (or the background) past every figure: it starts from the
  // layer's unshadowed light, and each ray the set left unblocked is traced past the figures.
  void addSetRays(size_t k, size_t layerSample, const SetLayer::TileReach& reach, TileScratch& scratch) const {
    const SetLayer::Sample& sample = layer_->sample(layerSample);
    scratch.setLight[k] = sample.base;
    const SetLayer::Ray* rays = layer_->rays(layerSample);
    const auto& boxes = scene_.figureBoxes();
    for (size_t j = 0; j < layer_->raysPerSample(); ++j) {
      if (rays[j].radiance == glm::vec3(0.0f)) continue;
      if (!reach.ray(j) || !segmentMeetsAny(boxes, sample.origin, rays[j].dir, rays[j].tfar)) {
        scratch.setLight[k] += rays[j].radiance;  // no figure is near enough to block it
        continue;
      }
      scratch.setOcclusion.push_back(makeRay(sample.origin, rays[j].dir, rays[j].tfar));
      scratch.setRays.push_back({k, rays[j].radiance});
    }
  }

  void trace(RTCScene scene, RTCIntersectContext& ctx, RTCRayHit* rays, size_t count) const {
    if (count == 0) return;
    if (s_.primaryStreams) rtcIntersect1M(scene, &ctx, rays, static_cast<unsigned>(count), sizeof(RTCRayHit));
    else for (size_t i = 0; i < count; ++i) rtcIntersect1(scene, &ctx, &rays[i]);
  }

  void occlude(RTCScene scene, RTCIntersectContext& ctx, RTCRay* rays, size_t count) const {
    if (count == 0) return;
    if (s_.occlusionRays == FrameSettings::OcclusionRays::Stream)
      rtcOccluded1M(scene, &ctx, rays, static_cast<unsigned>(count), sizeof(RTCRay));
    else
      occludePackets(scene, ctx, rays, count, s_.occlusionRays == FrameSettings::OcclusionRays::Packets ? packetWidth_ : 1);
  }

  template <typename R>
  static void record(std::vector<RTCRay>& into, const R* rays, size_t count, std::mutex& m) {
    std::lock_guard<std::mutex> lock(m);
    for (size_t i = 0; i < count; ++i) {
      if constexpr (std::is_same_v<R, RTCRayHit>) into.push_back(rays[i].ray);
      else into.push_back(rays[i]);
    }
  }

  glm::vec3 shade(const ShadePoint& sp, const std::vector<RTCRay>& occlusion,
                  const std::vector<glm::vec3>& lightPoints) const {
    const glm::vec3 albedo = albedoAt(sp.hit);
    uint32_t next = sp.firstOcclusion;
    size_t shadowed = 0;
    glm::vec3 radiance(0.0f);
    for (const RenderLight& light : lights_.lights) {
      glm::vec3 target = light.position;
      if (light.castsShadow) {
        target = lightPoints[sp.lightPoints + shadowed++];
        if (occluded(occlusion[next++])) continue;
      }
      if (lights(light, sp.hit)) radiance += lightTerm(light, sp.hit, albedo, sp.toViewer, target);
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
  const SetLayer* layer_;
  std::vector<size_t> shadowLights_;
  std::shared_ptr<const CmjTable> filmSamples_;
  LightSamplers lightSamplers_;
  int packetWidth_;
  SetLayer::FigureReach figureReach_;  // this frame's figures, for the layer's tile test
};

}  // namespace

Image renderFrame(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
                  const FrameSettings& settings, int64_t frame, RayCounts* counts, RayLog* log,
                  const SetLayer* layer) {
  Image image;
  image.width = settings.width;
  image.height = settings.height;
  image.rgb.assign(static_cast<size_t>(settings.width) * static_cast<size_t>(settings.height) * 3, 0.0f);
  const TileRenderer tiles(scene, camera, lights, settings, frame, layer);
  const int tx = (settings.width + kTileSize - 1) / kTileSize, ty = (settings.height + kTileSize - 1) / kTileSize;
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty, 1), [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t != r.end(); ++t) {
      const int x0 = (t % tx) * kTileSize, y0 = (t / tx) * kTileSize;
      tiles.render(x0, y0, std::min(x0 + kTileSize, settings.width), std::min(y0 + kTileSize, settings.height),
                   image.rgb.data(), counts, log);
    }
  });
  return image;
}

}  // namespace animconv::render
