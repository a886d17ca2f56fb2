#pragma once
// The set layer: for a clip's still set and camera, what each film sample sees of the set —
// the distance to it, the light it gets from the lights that cast no shadow, and, for each of
// its occlusion rays, the ray and the light the ray carries if the set does not block it — is
// the same in every frame. It is traced once per clip; then each frame traces only against
// the figures: a primary ray that meets a figure before the set is shaded in full, and a set
// sample only asks which of its unblocked rays a figure now blocks (its shadow, its ambient
// occlusion). Only the samples with a ray that some figure may reach during the frames to be
// rendered keep their rays; the others keep their light alone. The result is the image the
// integrator computes without the layer, up to float rounding (tested), at a fraction of the
// rays: most of a two-shot is the set.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "render/box.h"
#include "render/camera.h"
#include "render/light_sampling.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/set_tracer.h"
#include "render/still_plate.h"

namespace animconv::render {

struct FrameSettings;

class SetLayer {
 public:
  // An occlusion ray of a set sample that some figure may block, and the radiance it takes
  // off when one does (render/set_tracer.h). Its length follows from its kind (rayLength).
  using Ray = SetRay;

  // What of one tile the figures can reach this frame. A film ray of the tile can meet a
  // figure only if the tile overlaps a figure box's outline on the film; a set sample's ray
  // only if the figure box comes near the ray's bundle: for a shadow ray, the segment from the
  // middle of the tile's set points to its light, widened by their spread and the light's
  // radius; for an ambient ray, the tile's set points grown by the ray's length. Whatever
  // cannot be reached is not tested sample by sample.
  struct TileReach {
    bool film = true;
    std::array<bool, kMaxShadowLights> shadow{};
    bool ambient = true;
    bool ray(size_t j) const { return j < shadows ? shadow[j] : ambient; }
    bool anyRay() const {
      for (size_t l = 0; l < shadows; ++l)
        if (shadow[l]) return true;
      return ambient;
    }
    size_t shadows = 0;
  };
  // A figure box's outline on the film, in pixels.
  struct Outline {
    float lx, ly, hx, hy;
  };
  // The figures as the tile test sees them in one frame: made once per frame, asked per tile.
  // `cover` marks the pixels inside the outline of some figure part's box: a film ray through
  // any other pixel cannot meet a figure, though it may pass through a figure's box.
  struct FigureReach {
    std::vector<Box> boxes;
    std::vector<Outline> outlines;
    std::vector<uint8_t> cover;  // per pixel, row after row; 1: some part may be seen there
    int width = 0;
    bool covers(int x, int y) const { return cover[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] != 0; }
  };
  FigureReach figures(const std::vector<Box>& figureBoxes, const std::vector<Box>& partBoxes) const;
  TileReach reach(const FigureReach& figures, int x0, int y0, int x1, int y1) const;

  // Bytes of what the layer keeps for every sample (its distance, light and record index);
  // renderAnimation skips the layer when these alone exceed its budget.
  static size_t fixedBytesFor(const FrameSettings& s);

  // Traces the set alone, with the still frame's samples (kStillFrame). `figureSpace` holds
  // every box a figure occupies in the frames to be rendered (RenderScene::figureSpace): only
  // a sample with a ray that meets one keeps a record. If the records would pass
  // `recordBudget` bytes, the layer stops and is not complete(). `plate`, when given, is this
  // camera's still plate from an earlier layer (plate()): its pixels and its samples' light
  // are not traced again, only the samples' rays that the figures may block.
  SetLayer(const RenderScene& scene, const CameraRig& camera, const LightRig& lights, const FrameSettings& s,
           const std::vector<Box>& figureSpace, size_t recordBudget = SIZE_MAX,
           std::shared_ptr<const StillPlate> plate = nullptr);

  bool complete() const { return complete_; }
  size_t bytes() const;
  size_t recordCount() const { return origins_.size(); }

  // Along film sample k's ray to the set; infinite: the background.
  float distance(size_t k) const { return plate_->sampleDistance[k]; }
  // Pixel p (y * width + x) as its still samples see the set: many film samples, each with
  // its share of the set's own rays, traced once (FrameSettings::stillSamples). A pixel no
  // figure covers in a frame shows this light, less what the figures block of its samples'
  // rays. Its mean depth and shading normal (facing the camera; zero where it sees only the
  // background) guide the shadow filter (render/shadow_filter.h).
  const glm::vec3& pixelLight(size_t p) const { return plate_->light[p]; }
  const glm::vec3& normal(size_t p) const { return plate_->normal[p]; }
  const float& depth(size_t p) const { return plate_->depth[p]; }
  // The camera's still plate the pixels above come from, for a later layer of the same camera.
  const std::shared_ptr<const StillPlate>& plate() const { return plate_; }
  // The light sample k gets while no figure is in the way: from the lights that cast no
  // shadow, plus what each ray the set leaves open carries (the background, for a miss). A
  // frame takes off what the figures block.
  const glm::vec3& light(size_t k) const { return plate_->sampleLight[k]; }
  // Whether some figure may block one of sample k's rays in the frames to be rendered; then
  // its rays start at origin(k). Rays 0 .. shadowRays() - 1 go to the shadowing lights, the
  // others are ambient.
  bool reachable(size_t k) const { return record_[k] != kNoRecord; }
  glm::vec3 origin(size_t k) const { return origins_[record_[k]]; }
  const Ray* rays(size_t k) const { return &rays_[static_cast<size_t>(record_[k]) * raysPerSample_]; }
  size_t raysPerSample() const { return raysPerSample_; }
  size_t shadowRays() const { return lights_.size(); }
  // How far ray j of a sample reaches: to its light (kShadowRayReach of the unnormalized
  // direction), or the ambient-occlusion distance.
  float rayLength(size_t j) const { return j < lights_.size() ? kShadowRayReach : aoDistance_; }

 private:
  size_t tileIndex(int x, int y) const;
  struct RowRecords;  // one row's records as the build leaves them
  void joinRows(std::vector<RowRecords>& rows, uint32_t spp);

  // A shadowing light as the tile test sees it.
  struct LightReach {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
  };

  size_t raysPerSample_ = 0;
  CameraRig camera_;
  int width_ = 0, height_ = 0, tilesX_ = 0;
  float aoDistance_ = 0.0f;
  std::vector<LightReach> lights_;
  static constexpr uint32_t kNoRecord = 0xFFFFFFFFu;
  std::vector<Box> tileOrigins_;  // per tile: the points its reachable samples' rays start from
  // Per sample, (y * width + x) * spp + i (its distance and light are the plate's):
  std::vector<uint32_t> record_;
  std::shared_ptr<const StillPlate> plate_;
  // Per record: where its rays start, and raysPerSample_ rays.
  std::vector<glm::vec3> origins_;
  std::vector<Ray> rays_;
  bool complete_ = true;
};

// The camera's still plate alone, as `render --plates-only` makes it: the bytes a layer for
// any figures traces (only the samples' records depend on the figures), without the records.
std::shared_ptr<const StillPlate> traceStillPlate(const RenderScene& scene, const CameraRig& camera,
                                                  const LightRig& lights, const FrameSettings& s);
// Rows firstRow..endRow-1 of that plate alone, as a plates task of a farm traces a band of
// it (docs/farm.md): each pixel is traced as the whole plate traces it, so the bands placed
// side by side (StillPlate::place) are the whole plate's bytes.
std::shared_ptr<const StillPlate> traceStillPlateRows(const RenderScene& scene, const CameraRig& camera,
                                                      const LightRig& lights, const FrameSettings& s, int firstRow,
                                                      int endRow);

}  // namespace animconv::render
