#include "render/set_layer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "render/integrator.h"
#include "render/light_sampling.h"
#include "render/sampler.h"
#include "render/shading.h"

namespace animconv::render {

size_t SetLayer::fixedBytesFor(const FrameSettings& s) {
  const size_t samples = static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * static_cast<size_t>(s.spp);
  return samples * (sizeof(float) + sizeof(glm::vec3) + sizeof(uint32_t));
}

size_t SetLayer::bytes() const {
  return distance_.size() * (sizeof(float) + sizeof(glm::vec3) + sizeof(uint32_t)) +
         origins_.size() * sizeof(glm::vec3) + rays_.size() * sizeof(Ray);
}

// One row of film samples as the layer's build leaves it, before the rows are joined.
struct SetLayer::RowRecords {
  std::vector<uint32_t> sample;  // the sample each record belongs to, in the row
  std::vector<glm::vec3> origins;
  std::vector<Ray> rays;
};

namespace {

// What every sample of the layer's build shares.
struct SetTrace {
  const RenderScene& scene;
  const CameraRig& camera;
  const LightRig& rig;
  const FrameSettings& s;
  const std::vector<size_t>& shadowLights;
  const CmjTable& film;
  const LightSamplers& samplers;
  const std::vector<Box>& figureSpace;
};

// What one film sample sees of the set alone.
struct SetSample {
  float distance = std::numeric_limits<float>::infinity();
  glm::vec3 light{0.0f};   // with every ray the set leaves open
  glm::vec3 origin{0.0f};  // where its rays start
  bool reachable = false;  // some figure of these frames may block one of its rays
};

// Film sample i of pixel (x, y), of film pattern `film`, traced against the set alone; its
// rays go to `rays`, each with the light it carries, none where no figure can come near.
SetSample traceSetSample(const SetTrace& t, int x, int y, uint32_t i, uint32_t film, const LightPatterns& patterns,
                         RTCIntersectContext& ctx, std::vector<RTCRay>& occlusion, std::vector<glm::vec3>& lightPoints,
                         SetLayer::Ray* rays) {
  SetSample out;
  const glm::vec3 dir = t.camera.direction(x, y, t.film.square(i, film), t.s.width, t.s.height);
  RTCRayHit rh;
  rh.ray = makeRay(t.camera.eye, dir, std::numeric_limits<float>::infinity());
  rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(t.scene.setScene(), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
    out.light = background(dir);
    return out;  // no rays: the background has no shadows
  }
  SurfaceHit hit = t.scene.surface(rh);
  const glm::vec3 toViewer = -dir;
  out.distance = rh.ray.tfar;
  out.origin = prepareHit(hit, toViewer);
  writeOcclusionRays(hit, out.origin, t.rig, t.shadowLights, patterns, t.samplers, i, t.s.aoDistance, occlusion.data(),
                     lightPoints.data());
  const glm::vec3 albedo = albedoAt(hit);
  for (const RenderLight& light : t.rig.lights)
    if (!light.castsShadow && lights(light, hit)) out.light += lightTerm(light, hit, albedo, toViewer, light.position);
  for (size_t j = 0; j < occlusion.size(); ++j) {
    rays[j] = {{occlusion[j].dir_x, occlusion[j].dir_y, occlusion[j].dir_z}, glm::vec3(0.0f)};
    const float tfar = occlusion[j].tfar;
    rtcOccluded1(t.scene.setScene(), &ctx, &occlusion[j]);
    if (occlusion[j].tfar < 0.0f) continue;  // the set blocks it: it carries nothing
    if (j < t.shadowLights.size()) {
      const RenderLight& light = t.rig.lights[t.shadowLights[j]];
      if (lights(light, hit)) rays[j].radiance = lightTerm(light, hit, albedo, toViewer, lightPoints[j]);
    } else {
      rays[j].radiance = t.rig.ambient * albedo / static_cast<float>(t.s.aoSamples);
    }
    out.light += rays[j].radiance;  // in ray order, as the frames before the layer's records did
    // A ray no figure can come near in these frames is never asked again.
    if (segmentMeetsAny(t.figureSpace, out.origin, rays[j].dir, tfar)) out.reachable = out.reachable || rays[j].radiance != glm::vec3(0.0f);
    else rays[j].radiance = glm::vec3(0.0f);
  }
  return out;
}

}  // namespace

SetLayer::SetLayer(const RenderScene& scene, const CameraRig& camera, const LightRig& rig, const FrameSettings& s,
                   const std::vector<Box>& figureSpace, size_t recordBudget)
    : camera_(camera), width_(s.width), height_(s.height), tilesX_((s.width + kTileSize - 1) / kTileSize),
      aoDistance_(s.aoDistance) {
  const std::vector<size_t> shadowLights = shadowLightsOf(rig);
  for (const size_t l : shadowLights) lights_.push_back({rig.lights[l].position, rig.lights[l].radius});
  raysPerSample_ = shadowLights.size() + static_cast<size_t>(s.aoSamples);
  const auto spp = static_cast<uint32_t>(s.spp);
  const std::shared_ptr<const CmjTable> filmSamples = CmjTable::of(spp);
  const LightSamplers lightSamplers(spp, static_cast<uint32_t>(s.aoSamples));
  const SetTrace trace{scene, camera, rig, s, shadowLights, *filmSamples, lightSamplers, figureSpace};
  const size_t samples = static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * spp;
  distance_.assign(samples, std::numeric_limits<float>::infinity());
  light_.assign(samples, glm::vec3(0.0f));
  record_.assign(samples, kNoRecord);
  std::vector<RowRecords> rows(static_cast<size_t>(s.height));
  const size_t recordBytes = sizeof(glm::vec3) + raysPerSample_ * sizeof(Ray);
  std::atomic<size_t> recorded{0};
  std::atomic<bool> overBudget{false};
  tbb::parallel_for(tbb::blocked_range<int>(0, s.height), [&](const tbb::blocked_range<int>& range) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    std::vector<RTCRay> occlusion(raysPerSample_);
    std::vector<glm::vec3> lightPoints(shadowLights.size());
    std::vector<Ray> r(raysPerSample_);
    for (int y = range.begin(); y != range.end() && !overBudget; ++y) {
      RowRecords& row = rows[static_cast<size_t>(y)];
      for (int x = 0; x < s.width; ++x) {
        const uint64_t key = pixelKey(s.seed, kStillFrame, x, y);
        const uint32_t film = pixelPattern(key, kFilmDimension);
        const LightPatterns patterns = lightPatterns(key, shadowLights.size());
        for (uint32_t i = 0; i < spp; ++i) {
          const size_t inRow = static_cast<size_t>(x) * spp + i;
          const size_t k = static_cast<size_t>(y) * static_cast<size_t>(s.width) * spp + inRow;
          const SetSample sample = traceSetSample(trace, x, y, i, film, patterns, ctx, occlusion, lightPoints, r.data());
          distance_[k] = sample.distance, light_[k] = sample.light;
          if (!sample.reachable) continue;
          row.sample.push_back(static_cast<uint32_t>(inRow));
          row.origins.push_back(sample.origin);
          row.rays.insert(row.rays.end(), r.begin(), r.end());
        }
      }
      if ((recorded += row.origins.size()) * recordBytes > recordBudget) overBudget = true;
    }
  });
  if (overBudget) {
    complete_ = false;
    return;
  }
  joinRows(rows, spp);
}

// The rows joined in order, so the records do not depend on which thread traced which row.
void SetLayer::joinRows(std::vector<RowRecords>& rows, uint32_t spp) {
  size_t records = 0;
  for (const auto& row : rows) records += row.origins.size();
  origins_.reserve(records), rays_.reserve(records * raysPerSample_);
  tileOrigins_.resize(static_cast<size_t>(tilesX_) * static_cast<size_t>((height_ + kTileSize - 1) / kTileSize));
  for (int y = 0; y < height_; ++y) {
    auto& row = rows[static_cast<size_t>(y)];
    const size_t rowStart = static_cast<size_t>(y) * static_cast<size_t>(width_) * spp;
    for (size_t n = 0; n < row.origins.size(); ++n) {
      record_[rowStart + row.sample[n]] = static_cast<uint32_t>(origins_.size());
      origins_.push_back(row.origins[n]);
      // Each tile's reachable set points, for reach().
      tileOrigins_[tileIndex(static_cast<int>(row.sample[n] / spp), y)].extend(row.origins[n]);
    }
    rays_.insert(rays_.end(), row.rays.begin(), row.rays.end());
    row = {};
  }
}

size_t SetLayer::tileIndex(int x, int y) const {
  return static_cast<size_t>(y / kTileSize) * static_cast<size_t>(tilesX_) + static_cast<size_t>(x / kTileSize);
}

namespace {

// The box's outline on the film: the pixel bounds of its projected corners, a pixel wider.
// A box reaching behind the camera may cover anything: the whole film.
SetLayer::Outline outlineOf(const CameraRig& c, const Box& b, int width, int height) {
  SetLayer::Outline o{1e30f, 1e30f, -1e30f, -1e30f};
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 q = glm::vec3(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z) - c.eye;
    const float z = glm::dot(q, c.forward);
    if (z < 1e-3f) return {-1e30f, -1e30f, 1e30f, 1e30f};
    const float px = (glm::dot(q, c.right) / (z * c.tanHalfFov * c.aspect) + 1.0f) * 0.5f * static_cast<float>(width);
    const float py = (1.0f - glm::dot(q, c.up) / (z * c.tanHalfFov)) * 0.5f * static_cast<float>(height);
    o.lx = std::min(o.lx, px - 1.0f), o.hx = std::max(o.hx, px + 1.0f);
    o.ly = std::min(o.ly, py - 1.0f), o.hy = std::max(o.hy, py + 1.0f);
  }
  return o;
}

}  // namespace

SetLayer::FigureReach SetLayer::figures(const std::vector<Box>& figureBoxes, const std::vector<Box>& partBoxes) const {
  FigureReach f;
  for (const Box& b : figureBoxes) {
    if (b.empty()) continue;
    f.boxes.push_back(b);
    f.outlines.push_back(outlineOf(camera_, b, width_, height_));
  }
  f.width = width_;
  f.cover.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), 0);
  for (const Box& b : partBoxes) {
    if (b.empty()) continue;
    const Outline o = outlineOf(camera_, b, width_, height_);  // a pixel wider than the box
    const int x0 = std::max(0, static_cast<int>(std::floor(std::max(o.lx, -1.0f))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::max(o.ly, -1.0f))));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(std::min(o.hx, static_cast<float>(width_)))));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(std::min(o.hy, static_cast<float>(height_)))));
    for (int y = y0; y <= y1; ++y)
      std::fill(f.cover.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x0)),
                f.cover.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x1) + 1),
                uint8_t{1});
  }
  return f;
}

SetLayer::TileReach SetLayer::reach(const FigureReach& figures, int x0, int y0, int x1, int y1) const {
  TileReach r;
  r.film = r.ambient = false;
  r.shadows = lights_.size();
  const Box& origins = tileOrigins_[tileIndex(x0, y0)];
  const glm::vec3 middle = 0.5f * (origins.lo + origins.hi);
  const float spread = 0.5f * glm::length(origins.hi - origins.lo);
  for (size_t f = 0; f < figures.boxes.size(); ++f) {
    const Box& b = figures.boxes[f];
    const Outline& o = figures.outlines[f];
    r.film = r.film || (o.hx >= static_cast<float>(x0) && o.lx <= static_cast<float>(x1) &&
                        o.hy >= static_cast<float>(y0) && o.ly <= static_cast<float>(y1));
    if (origins.empty()) continue;  // the tile sees only the background
    r.ambient = r.ambient || overlap(b.grown(aoDistance_), origins);
    // A shadow ray runs from a set point to a point of the light's disc; every point of it
    // lies within max(spread, radius) of the segment between the middles (convexity).
    for (size_t l = 0; l < lights_.size(); ++l) {
      if (r.shadow[l]) continue;
      const glm::vec3 toLight = lights_[l].centre - middle;
      r.shadow[l] = segmentMeets(b.grown(std::max(spread, lights_[l].radius)), middle, 1.0f / toLight, 1.0f);
    }
  }
  return r;
}

}  // namespace animconv::render
