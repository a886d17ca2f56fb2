#include "render/set_layer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "render/integrator.h"
#include "render/set_tracer.h"

namespace animconv::render {

size_t SetLayer::fixedBytesFor(const FrameSettings& s) {
  const size_t pixels = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  return pixels * static_cast<size_t>(s.spp) * (sizeof(float) + sizeof(glm::vec3) + sizeof(uint32_t)) +
         pixels * (2 * sizeof(glm::vec3) + sizeof(float));
}

size_t SetLayer::bytes() const {
  return record_.size() * sizeof(uint32_t) + (plate_ ? plate_->bytes() : 0) +
         origins_.size() * sizeof(glm::vec3) + rays_.size() * sizeof(Ray);
}

// One row of film samples as the layer's build leaves it, before the rows are joined.
struct SetLayer::RowRecords {
  std::vector<uint32_t> sample;  // the sample each record belongs to, in the row
  std::vector<glm::vec3> origins;
  std::vector<Ray> rays;
};

SetLayer::SetLayer(const RenderScene& scene, const CameraRig& camera, const LightRig& rig, const FrameSettings& s,
                   const std::vector<Box>& figureSpace, size_t recordBudget, std::shared_ptr<const StillPlate> plate)
    : camera_(camera), width_(s.width), height_(s.height), tilesX_((s.width + kTileSize - 1) / kTileSize),
      aoDistance_(s.aoDistance) {
  for (const size_t l : shadowLightsOf(rig)) lights_.push_back({rig.lights[l].position, rig.lights[l].radius});
  raysPerSample_ = lights_.size() + static_cast<size_t>(s.aoSamples);
  const auto spp = static_cast<uint32_t>(s.spp);
  const size_t pixels = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  record_.assign(pixels * spp, kNoRecord);
  // The camera's still plate, traced here unless an earlier layer of this camera left it.
  if (plate && (plate->pixels() != pixels || plate->samplesPerPixel() != spp)) plate = nullptr;
  std::shared_ptr<StillPlate> traced;
  if (!plate) traced = std::make_shared<StillPlate>(pixels, spp);
  std::vector<RowRecords> rows(static_cast<size_t>(s.height));
  const size_t recordBytes = sizeof(glm::vec3) + raysPerSample_ * sizeof(Ray);
  std::atomic<size_t> recorded{0};
  std::atomic<bool> overBudget{false};
  tbb::parallel_for(tbb::blocked_range<int>(0, s.height), [&](const tbb::blocked_range<int>& range) {
    SetTracer tracer(scene, camera, rig, s, figureSpace);
    std::vector<SetSample> samples(spp);
    std::vector<Ray> r(spp * raysPerSample_);
    for (int y = range.begin(); y != range.end() && !overBudget; ++y) {
      RowRecords& row = rows[static_cast<size_t>(y)];
      for (int x = 0; x < s.width; ++x) {
        const size_t p = static_cast<size_t>(y) * static_cast<size_t>(s.width) + static_cast<size_t>(x);
        StillPixel still;
        tracer.trace(x, y, traced ? &still : nullptr, samples.data(), r.data());
        if (traced) traced->light[p] = still.light, traced->normal[p] = still.normal, traced->depth[p] = still.depth;
        for (uint32_t i = 0; i < spp; ++i) {
          const size_t k = p * spp + i;
          if (traced) traced->sampleDistance[k] = samples[i].distance, traced->sampleLight[k] = samples[i].light;
          if (!samples[i].reachable) continue;
          row.sample.push_back(static_cast<uint32_t>(static_cast<size_t>(x) * spp + i));
          row.origins.push_back(samples[i].origin);
          row.rays.insert(row.rays.end(), r.begin() + static_cast<std::ptrdiff_t>(i * raysPerSample_),
                          r.begin() + static_cast<std::ptrdiff_t>((i + 1) * raysPerSample_));
        }
      }
      if ((recorded += row.origins.size()) * recordBytes > recordBudget) overBudget = true;
    }
  });
  if (overBudget) {
    complete_ = false;
    return;
  }
  plate_ = traced ? std::shared_ptr<const StillPlate>(std::move(traced)) : std::move(plate);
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
    if (x0 > x1) continue;  // wholly beside the film (a close shot leaves parts out)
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

std::shared_ptr<const StillPlate> traceStillPlate(const RenderScene& scene, const CameraRig& camera,
                                                  const LightRig& lights, const FrameSettings& s) {
  return traceStillPlateRows(scene, camera, lights, s, 0, s.height);
}

std::shared_ptr<const StillPlate> traceStillPlateRows(const RenderScene& scene, const CameraRig& camera,
                                                      const LightRig& lights, const FrameSettings& s, int firstRow,
                                                      int endRow) {
  const std::vector<Box> noFigures;
  const auto spp = static_cast<size_t>(s.spp), width = static_cast<size_t>(s.width);
  auto band = std::make_shared<StillPlate>(width * static_cast<size_t>(endRow - firstRow), spp);
  tbb::parallel_for(tbb::blocked_range<int>(firstRow, endRow), [&](const tbb::blocked_range<int>& range) {
    SetTracer tracer(scene, camera, lights, s, noFigures);
    std::vector<SetSample> samples(spp);
    std::vector<SetRay> rays(spp * tracer.raysPerSample());
    for (int y = range.begin(); y != range.end(); ++y)
      for (size_t x = 0; x < width; ++x) {
        const size_t p = static_cast<size_t>(y - firstRow) * width + x;
        StillPixel still;
        tracer.trace(static_cast<int>(x), y, &still, samples.data(), rays.data());
        band->light[p] = still.light, band->normal[p] = still.normal, band->depth[p] = still.depth;
        for (size_t i = 0; i < spp; ++i)
          band->sampleDistance[p * spp + i] = samples[i].distance, band->sampleLight[p * spp + i] = samples[i].light;
      }
  });
  return band;
}

}  // namespace animconv::render
