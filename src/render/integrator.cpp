#include "render/integrator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>

#include <glm/geometric.hpp>

#include "render/hit_batch.h"
#include "render/light_sampling.h"
#include "render/ray_packets.h"
#include "render/sampler.h"
#include "render/set_layer.h"
#include "render/shading.h"
#include "render/shadow_filter.h"
#include "render/tile_lanes.h"

namespace animconv::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// A set sample's occlusion ray, traced against the figures only: the sample it darkens, and
// by how much, when a figure blocks it.
struct SetRay {
  size_t sample;
  glm::vec3 radiance;
  bool shadow;  // a shadow ray, not an ambient one
};

// What a set sample's rays that a figure may block carry, for the shadow filter.
struct SetSplit {
  glm::vec3 shadowLight{0.0f}, ambientLight{0.0f};
  float shadowBlocked = 0, ambientBlocked = 0;
};

// A worker's buffers, kept from tile to tile: allocating them per tile cost more page faults
// than the shading itself.
struct TileScratch {
  std::vector<RTCRayHit> primary;       // the film rays Embree traces (grown, never shrunk)
  HitBatch hits;                        // what they hit, as arrays of lanes
  std::vector<uint32_t> hitOf;          // per sample: its hit in `hits`, or kNoHit
  std::optional<OcclusionPackets> packets;  // one kind of the hits' occlusion rays at a time
  std::vector<RTCRay> setOcclusion;     // set samples' rays, against the figures alone
  std::vector<SetRay> setRays;
  std::vector<glm::vec3> setBlocked;    // per sample: what the figures block of its set light
  std::vector<SetSplit> setSplit;       // per sample: its light split for the shadow filter
  std::vector<uint32_t> filmRay;        // per sample: its ray in `primary`, or kNotTraced
  std::vector<uint64_t> stillKey;       // per pixel: its key in the still frame (film, set lights)
};

constexpr uint32_t kNotTraced = 0xFFFFFFFFu;  // a film ray that passes no figure
constexpr uint32_t kNoHit = 0xFFFFFFFFu;      // a sample that sees the set's layer or the background

bool occluded(const RTCRay& r) { return r.tfar < 0.0f; }  // Embree sets -inf on a hit
bool hitSomething(const RTCRayHit& rh) { return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID; }

class TileRenderer {
 public:
  TileRenderer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights,
               const FrameSettings& s, int64_t frame, const SetLayer* layer, ShadowFilm* film)
      : scene_(scene), camera_(camera), lights_(lights), s_(s), frame_(frame), layer_(layer), film_(film),
        shadowLights_(shadowLightsOf(lights)), filmSamples_(CmjTable::of(static_cast<uint32_t>(s.spp))),
        lightSamplers_(static_cast<uint32_t>(s.spp), static_cast<uint32_t>(s.aoSamples)),
        packetWidth_(nativePacketWidth(scene.device())),
        figureReach_(layer ? layer->figures(scene.figureBoxes(), scene.figurePartBoxes()) : SetLayer::FigureReach{}) {}

  // One tile, as a wavefront: its film rays, what they hit, the hits' occlusion rays (and the
  // set samples' rays past the figures), the shading, then its pixels.
  void render(int x0, int y0, int x1, int y1, float* out, RayCounts* counts, RayLog* log) const {
    // A context per call: Embree keeps the instance stack of a traversal in it.
    RTCIntersectContext coherent, incoherent;
    rtcInitIntersectContext(&coherent);
    coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcInitIntersectContext(&incoherent);
    incoherent.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    thread_local TileScratch scratch;
    const Tile tile{x0, y0, x1, y1, static_cast<size_t>((x1 - x0) * (y1 - y0)) * static_cast<size_t>(s_.spp)};
    const SetLayer::TileReach reach = layer_ ? layer_->reach(figureReach_, x0, y0, x1, y1) : SetLayer::TileReach{};
    if (layer_ && !reach.film && !reach.anyRay()) {
      writeStillPixels(tile, out);
      return;
    }
    scratch.hits.reset(std::max(tile.samples, scratch.hits.capacity()), shadowLights_.size(),
                       static_cast<size_t>(s_.aoSamples));

    const size_t traced = traceFilm(tile, reach, coherent, scratch, log);
    gatherHits(tile, reach, scratch);
    finishHits(scratch.hits);
    traceOcclusion(incoherent, scratch, log);
    if (counts) {
      counts->primary += traced;
      counts->occlusion += scratch.hits.size() * (shadowLights_.size() + static_cast<size_t>(s_.aoSamples)) +
                           scratch.setOcclusion.size();
    }
    shadeHits(scratch.hits, lights_, s_.aoSamples);
    writePixels(tile, scratch, out);
  }

 private:
  struct Tile {
    int x0, y0, x1, y1;
    size_t samples;  // of all its pixels, pixel after pixel, row after row
  };

  // Every sample's point on the film, then their directions in SIMD lanes, then the rays to
  // trace; returns how many. With the set layer only the figures are traced, up to the set,
  // and only the rays that pass through a figure's box go to Embree at all; the others see the
  // set. The layer's tile test (SetLayer::reach) spares all of it where no figure is near.
  size_t traceFilm(const Tile& t, const SetLayer::TileReach& reach, RTCIntersectContext& coherent, TileScratch& scratch,
                   RayLog* log) const {
    auto& primary = scratch.primary;
    auto& filmRay = scratch.filmRay;
    HitBatch& hits = scratch.hits;
    if (primary.size() < t.samples) primary.resize(t.samples);
    filmRay.assign(t.samples, kNotTraced);
    size_t traced = 0;
    auto addFilmRay = [&](size_t sample, glm::vec3 dir, float tfar) {
      filmRay[sample] = static_cast<uint32_t>(traced);
      RTCRayHit& rh = primary[traced++];
      rh.ray = makeRay(camera_.eye, dir, tfar);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    };
    scratch.stillKey.clear();
    if (layer_ && !reach.film) return 0;
    const auto spp = static_cast<uint32_t>(s_.spp);
    size_t k = 0;
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x) {
        scratch.stillKey.push_back(pixelKey(s_.seed, kStillFrame, x, y));
        const uint32_t pattern = pixelPattern(scratch.stillKey.back(), kFilmDimension);
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          const glm::vec2 u = filmSamples_->square(i, pattern);
          hits.film.set(k, {static_cast<float>(x) + u.x, static_cast<float>(y) + u.y});
        }
      }
    aimFilmRays(camera_, s_.width, s_.height, hits.film, hits.rayDir, t.samples);
    if (!layer_) {
      for (k = 0; k < t.samples; ++k) addFilmRay(k, hits.rayDir[k], kInfinity);
    } else {
      const auto& boxes = scene_.figureBoxes();
      k = 0;
      for (int y = t.y0; y < t.y1; ++y)
        for (int x = t.x0; x < t.x1; ++x)
          for (uint32_t i = 0; i < spp; ++i, ++k) {
            if (!figureReach_.covers(x, y)) continue;  // no figure part's outline covers the pixel
            const float distance = layer_->distance(sampleIndex(x, y, i));
            if (segmentMeetsAny(boxes, camera_.eye, hits.rayDir[k], distance)) addFilmRay(k, hits.rayDir[k], distance);
          }
    }
    if (log) record(log->primary, primary.data(), traced, log->mutex);
    trace(layer_ ? scene_.figureScene() : scene_.scene(), coherent, primary.data(), traced);
    return traced;
  }

  // The hits, gathered into the batch's lanes. A set sample behind no figure instead sends
  // the rays the set left unblocked, to learn which ones a figure blocks now.
  void gatherHits(const Tile& t, const SetLayer::TileReach& reach, TileScratch& scratch) const {
    const auto spp = static_cast<uint32_t>(s_.spp);
    HitBatch& hits = scratch.hits;
    scratch.hitOf.assign(t.samples, kNoHit);
    scratch.setOcclusion.clear();
    scratch.setRays.clear();
    if (scratch.setBlocked.size() < t.samples) scratch.setBlocked.resize(t.samples), scratch.setSplit.resize(t.samples);
    size_t k = 0, pixel = 0;
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x, ++pixel) {
        // Drawn only when a sample of the pixel needs them: most pixels see the set or a figure.
        // A hit means traceFilm ran over the tile and left the pixel's still key.
        LightPatterns moving, still;
        bool haveMoving = false, haveStill = false;
        auto patternsFor = [&](bool figure) -> const LightPatterns& {
          const size_t lights = shadowLights_.size();
          if (figure && !haveMoving) moving = lightPatterns(pixelKey(s_.seed, frame_, x, y), lights), haveMoving = true;
          if (!figure && !haveStill) still = lightPatterns(scratch.stillKey[pixel], lights), haveStill = true;
          return figure ? moving : still;
        };
        for (uint32_t i = 0; i < spp; ++i, ++k) {
          const uint32_t ray = scratch.filmRay[k];
          if (ray != kNotTraced && hitSomething(scratch.primary[ray])) {
            scratch.hitOf[k] = static_cast<uint32_t>(hits.size());
            gather(scratch.primary[ray], i, patternsFor, hits.add(), hits);
          } else if (layer_) {
            addSetRays(k, sampleIndex(x, y, i), reach, scratch);
          }
        }
      }
  }

  // The hits' occlusion rays, one kind at a time: toward each shadowing light, then each
  // ambient direction; then the set samples' rays, against the figures alone.
  void traceOcclusion(RTCIntersectContext& incoherent, TileScratch& scratch, RayLog* log) const {
    HitBatch& hits = scratch.hits;
    if (!scratch.packets) scratch.packets.emplace(packetWidth_);
    OcclusionPackets& packets = *scratch.packets;
    auto traceKind = [&](float tfar, float* open) {
      packets.load(hits.size(), hits.origin, hits.rayDir, tfar);
      if (log) {
        std::lock_guard<std::mutex> lock(log->mutex);
        packets.appendTo(log->occlusion);
      }
      packets.occlude(scene_.scene(), incoherent, s_.occlusionRays);
      packets.countOpen(open);
    };
    for (size_t l = 0; l < shadowLights_.size(); ++l) {
      aimShadowRays(hits, lights_.lights[shadowLights_[l]], l);
      std::fill_n(hits.lightOpen[l], hits.size(), 0.0f);
      traceKind(kShadowRayReach, hits.lightOpen[l]);
    }
    std::fill_n(hits.ambientOpen, hits.size(), 0.0f);
    for (size_t a = 0; a < static_cast<size_t>(s_.aoSamples); ++a) {
      aimAmbientRays(hits, a);
      traceKind(s_.aoDistance, hits.ambientOpen);
    }
    occlude(scene_.figureScene(), incoherent, scratch.setOcclusion.data(), scratch.setOcclusion.size());
    for (size_t r = 0; r < scratch.setRays.size(); ++r) {
      if (!occluded(scratch.setOcclusion[r])) continue;
      const SetRay& ray = scratch.setRays[r];
      scratch.setBlocked[ray.sample] += ray.radiance;
      SetSplit& split = scratch.setSplit[ray.sample];
      (ray.shadow ? split.shadowBlocked : split.ambientBlocked) += luminance(ray.radiance);
    }
  }

  // Each pixel: the mean of its samples, a hit's shading, the set layer's light or the
  // background; a pixel whose samples meet no figure shows the layer's still light for the
  // pixel instead. With the shadow filter, the pixel's unblocked light instead, and the light
  // split the filter takes the blocked shares off it with (render/shadow_filter.h).
  void writePixels(const Tile& t, const TileScratch& scratch, float* out) const {
    const auto spp = static_cast<uint32_t>(s_.spp);
    const HitBatch& hits = scratch.hits;
    const Vec3Lanes radiance = hits.radiance;
    const float toMean = 1.0f / static_cast<float>(spp);
    size_t k = 0;
    for (int y = t.y0; y < t.y1; ++y) {
      if (layer_ && y + 1 < t.y1) prefetchRow(t, y + 1);
      for (int x = t.x0; x < t.x1; ++x, k += spp) {
        const size_t pixel = static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x);
        bool still = layer_ != nullptr;
        for (uint32_t i = 0; i < spp && still; ++i) still = scratch.hitOf[k + i] == kNoHit;
        // Without the film, the pixel's light; with it, its unblocked light, which the filter
        // takes the blocked shares off.
        glm::vec3 sum(0.0f), unblocked(0.0f);
        ShadowFilm::Pixel split;
        for (uint32_t i = 0; i < spp; ++i) {
          const uint32_t hit = scratch.hitOf[k + i];
          if (hit != kNoHit) {
            if (!film_) {
              sum += radiance[hit];
            } else {
              unblocked += hits.unblocked[hit];
              split.shadowLight += hits.shadowLight[hit], split.ambientLight += hits.ambientLight[hit];
              split.shadowBlocked += hits.shadowBlocked[hit], split.ambientBlocked += hits.ambientBlocked[hit];
              split.depth += scratch.primary[scratch.filmRay[k + i]].ray.tfar;
              split.normal += hits.normal[hit];
            }
          } else if (layer_) {
            const glm::vec3& light = still ? layer_->pixelLight(pixel) : layer_->light(sampleIndex(x, y, i));
            if (!film_) {
              sum += light - scratch.setBlocked[k + i];
            } else {
              const SetSplit& set = scratch.setSplit[k + i];
              unblocked += light;
              split.shadowLight += set.shadowLight, split.ambientLight += set.ambientLight;
              split.shadowBlocked += set.shadowBlocked, split.ambientBlocked += set.ambientBlocked;
              if (!still) {
                split.depth += std::min(layer_->distance(sampleIndex(x, y, i)), kBackgroundDepth);
                split.normal += layer_->normal(pixel);
              }
            }
          } else {
            const RTCRay& ray = scratch.primary[scratch.filmRay[k + i]].ray;
            const glm::vec3 sky = background(glm::vec3(ray.dir_x, ray.dir_y, ray.dir_z));
            sum += sky;
            unblocked += sky;
            split.depth += kBackgroundDepth;
          }
        }
        const glm::vec3 c = (film_ ? unblocked : sum) * toMean;
        float* px = out + 3 * pixel;
        px[0] = c.x, px[1] = c.y, px[2] = c.z;
        if (film_) {
          // A still pixel whose rays no figure comes near holds nothing but the plate's depth
          // and normal: the film kept them from the last frame on this plate.
          const bool plain = still && split.shadowLight == glm::vec3(0.0f) && split.ambientLight == glm::vec3(0.0f) &&
                             split.shadowBlocked == 0.0f && split.ambientBlocked == 0.0f;
          if (plain && film_->plain(pixel)) continue;
          setFilm(pixel, split, still, plain);
        }
      }
    }
  }

  // The film's pixel from its samples' sums (`split`, made means in place: a copy of it costs a
  // stall of the store it was just built from): a still pixel takes the plate's depth and
  // normal for each sample (its own were not summed), and every sum becomes the samples' mean.
  void setFilm(size_t pixel, ShadowFilm::Pixel& split, bool still, bool plain) const {
    const auto spp = static_cast<uint32_t>(s_.spp);
    const float toMean = 1.0f / static_cast<float>(spp);
    if (still)
      for (uint32_t i = 0; i < spp; ++i) split.depth += layer_->depth(pixel), split.normal += layer_->normal(pixel);
    split.shadowLight *= toMean, split.ambientLight *= toMean;
    split.shadowBlocked *= toMean, split.ambientBlocked *= toMean;
    split.shadowCarried = luminance(split.shadowLight), split.ambientCarried = luminance(split.ambientLight);
    split.depth *= toMean, split.normal *= toMean;
    film_->set(pixel, split, plain);
  }

  // A tile no figure comes near (SetLayer::reach): no film ray of it can meet a figure and no
  // ray of its set samples can pass one, so each pixel is still and its rays carry nothing:
  // the sums writePixels makes for such a pixel, without gathering its samples first.
  void writeStillPixels(const Tile& t, float* out) const {
    const auto spp = static_cast<uint32_t>(s_.spp);
    const float toMean = 1.0f / static_cast<float>(spp);
    for (int y = t.y0; y < t.y1; ++y) {
      if (y + 1 < t.y1) prefetchRow(t, y + 1);
      for (int x = t.x0; x < t.x1; ++x) {
        const size_t pixel = static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x);
        const glm::vec3& light = layer_->pixelLight(pixel);
        glm::vec3 unblocked(0.0f);
        for (uint32_t i = 0; i < spp; ++i) unblocked += light;
        const glm::vec3 c = unblocked * toMean;
        float* px = out + 3 * pixel;
        px[0] = c.x, px[1] = c.y, px[2] = c.z;
        if (film_ && !film_->plain(pixel)) {
          ShadowFilm::Pixel none;
          setFilm(pixel, none, true, true);
        }
      }
    }
  }

  // The layer's still light, normal and depth of a tile's next row, asked for while this row
  // is written: each row of a tile lies on other pages than the last, and waiting for them
  // was most of the time spent writing the pixels (with the prefetch a 720p frame takes 9 %
  // less CPU).
  void prefetchRow(const Tile& t, int y) const {
    const size_t first = static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(t.x0);
    const size_t n = static_cast<size_t>(t.x1 - t.x0);
    auto lines = [](const void* p, size_t bytes) {
      const char* c = static_cast<const char*>(p);
      for (size_t b = 0; b < bytes; b += 64) __builtin_prefetch(c + b);
      __builtin_prefetch(c + bytes - 1);
    };
    lines(&layer_->pixelLight(first), n * sizeof(glm::vec3));
    lines(&layer_->normal(first), n * sizeof(glm::vec3));
    lines(&layer_->depth(first), n * sizeof(float));
  }

  size_t sampleIndex(int x, int y, uint32_t i) const {
    return (static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x)) * static_cast<size_t>(s_.spp) + i;
  }

  // What film ray `rh`, sample i of its pixel, hit: its lanes j of the batch, with the samples
  // its shadow and ambient rays will take. Only the gathering is done here, one hit at a time;
  // the arithmetic on it runs in SIMD lanes (render/tile_lanes.h).
  template <typename PatternsFor>
  void gather(const RTCRayHit& rh, uint32_t i, PatternsFor& patternsFor, size_t j, HitBatch& hits) const {
    const SurfaceHit hit = scene_.surfaceBeforeUnit(rh);  // finishHits() makes its normals unit
    const glm::vec3 toViewer = -glm::vec3(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    hits.position.set(j, hit.position);
    hits.normal.set(j, hit.normal);
    hits.geometric.set(j, hit.geometric);
    hits.toViewer.set(j, toViewer);
    hits.albedo.set(j, albedoAt(hit));
    const Reflectance r = Reflectance::of(*hit.material);
    hits.specular[j] = r.specular, hits.shininess[j] = r.shininess;
    hits.figure[j] = hit.figure ? 1.0f : 0.0f;
    const LightPatterns& patterns = patternsFor(hit.figure);
    for (size_t l = 0; l < shadowLights_.size(); ++l) hits.lightDisc[l].set(j, lightSamplers_.light->disc(i, patterns.light[l]));
    const uint32_t ao = lightSamplers_.aoSamples;
    for (uint32_t a = 0; a < ao; ++a) hits.ambientDisc[a].set(j, lightSamplers_.ambient->disc(i * ao + a, patterns.ambient));
  }

  // Tile sample k sees the set (or the background) past every figure: it starts from the
  // light the layer says reaches it, and each of its rays that a figure's box comes near is
  // traced past the figures, to take off what a figure blocks. A tile no figure comes near
  // reads the light alone.
  void addSetRays(size_t k, size_t layerSample, const SetLayer::TileReach& reach, TileScratch& scratch) const {
    scratch.setBlocked[k] = glm::vec3(0.0f);
    SetSplit& split = scratch.setSplit[k];
    split = {};
    // Where no figure comes near this tile, nothing is blocked and the filter pools nothing.
    if (!reach.anyRay() || !layer_->reachable(layerSample)) return;
    const glm::vec3 origin = layer_->origin(layerSample);
    const SetLayer::Ray* rays = layer_->rays(layerSample);
    const auto& boxes = scene_.figureBoxes();
    for (size_t j = 0; j < layer_->raysPerSample(); ++j) {
      if (rays[j].radiance == glm::vec3(0.0f)) continue;  // nothing to take off
      const float tfar = layer_->rayLength(j);
      if (!reach.ray(j) || !segmentMeetsAny(boxes, origin, rays[j].dir, tfar)) continue;
      scratch.setOcclusion.push_back(makeRay(origin, rays[j].dir, tfar));
      const bool shadow = j < layer_->shadowRays();
      scratch.setRays.push_back({k, rays[j].radiance, shadow});
      // A figure could block what it carries: the shadow filter weighs it, blocked or not.
      // Only rays that meet a figure's box in this frame count, so that which other frames
      // the layer serves changes nothing.
      (shadow ? split.shadowLight : split.ambientLight) += rays[j].radiance;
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

  const RenderScene& scene_;
  const CameraRig& camera_;
  const LightRig& lights_;
  const FrameSettings& s_;
  int64_t frame_;
  const SetLayer* layer_;
  ShadowFilm* film_;  // null: no shadow filter; each tile writes its own pixels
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
  const int radius = settings.shadowFilter ? shadowFilterRadius(settings.spp) : 0;
  // The film is kept from frame to frame on the thread that renders them: its 14 floats a
  // pixel (52 MB at 1280x720, 116 MB at 1920x1080) are above malloc's mmap threshold, so a
  // fresh film came from the kernel as new pages each frame, and faulting them in took a
  // third of a 1080p frame. Every pixel is written before it is read.
  thread_local std::unique_ptr<ShadowFilm> kept;
  ShadowFilm* film = nullptr;
  if (radius > 0) {
    if (!kept || kept->width() != settings.width || kept->height() != settings.height)
      kept.reset(), kept = std::make_unique<ShadowFilm>(settings.width, settings.height);
    film = kept.get();
    film->beginFrame(layer ? layer->plate() : nullptr);
  }
  const TileRenderer tiles(scene, camera, lights, settings, frame, layer, film);
  const int tx = (settings.width + kTileSize - 1) / kTileSize, ty = (settings.height + kTileSize - 1) / kTileSize;
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty, 1), [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t != r.end(); ++t) {
      const int x0 = (t % tx) * kTileSize, y0 = (t / tx) * kTileSize;
      tiles.render(x0, y0, std::min(x0 + kTileSize, settings.width), std::min(y0 + kTileSize, settings.height),
                   image.rgb.data(), counts, log);
    }
  });
  if (film) filterShadows(*film, radius, image);
  return image;
}

void FrameSettings::useSamplesPerPixel(int samples) {
  const FrameSettings full;
  spp = samples;
  stillSamplesPerPixel = std::min(full.stillSamplesPerPixel, kStillSamplesPerFilmSample * samples);
  setRaysPerPixel = std::min(full.setRaysPerPixel, kSetRaysPerFilmSample * samples);
}

}  // namespace animconv::render
