#include "render/clip_frames.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "render/set_builder.h"
#include "render/set_layer.h"

namespace animconv::render {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

float aspectOf(const FrameSettings& s) { return static_cast<float>(s.width) / static_cast<float>(s.height); }
}  // namespace

bool drawsWithSetLayers(const FrameSettings& settings, bool setLayer, size_t layerBudget) {
  return setLayer && SetLayer::fixedBytesFor(settings) <= layerBudget;
}

ClipFrames::ClipFrames(const scene::Scene& scene, const AnimationClip& clip, direction::ShotList shots,
                       const FrameSettings& settings, int64_t first, int64_t last, bool setLayer, size_t layerBudget)
    : clip_(clip), shots_(std::move(shots)), settings_(settings), first_(first), last_(last),
      useLayer_(drawsWithSetLayers(settings, setLayer, layerBudget)), layerBudget_(layerBudget),
      world_(clip, buildSet(scene.stage)), camera_(cameraOf(shots_.at(first), aspectOf(settings))),
      shot_(shots_.indexAt(first)), lights_(lightsFor(scene)) {}

ClipFrames::~ClipFrames() = default;

// The layer for frame f: the last one while f is in its span; else one for the frames from f
// to the last of its shot, halved until its records fit the budget. A span never crosses a
// cut, so whether f has a layer depends on f and its shot's camera alone, not on where a
// chunk starts or ends.
void ClipFrames::layerFor(int64_t frame) {
  if (!useLayer_ || (layer_ && frame >= spanFirst_ && frame <= spanLast_)) return;
  layer_.reset();
  const auto t0 = std::chrono::steady_clock::now();
  const size_t recordBudget = layerBudget_ - SetLayer::fixedBytesFor(settings_);
  const int64_t last = std::min(last_, shots_.at(frame).last);
  const auto known = plates_.find(cameraKey());
  std::shared_ptr<const StillPlate> plate = known == plates_.end() ? nullptr : known->second;
  const bool inMemory = plate != nullptr;
  const std::string plateKey = plateFiles_ ? plateKeys_->at(frame).settings : std::string();
  if (!plate && plateFiles_) {
    plate = plateFiles_->load(plateKey, settings_.width, settings_.height, static_cast<size_t>(settings_.spp));
    if (plate) ++platesRead_;
  }
  for (int64_t length = last - frame + 1; length >= 1; length = length / 2) {
    auto layer = std::make_unique<SetLayer>(world_, camera_, lights_, settings_,
                                            world_.figureSpace(clip_, frame, frame + length - 1), recordBudget, plate);
    ++layersBuilt_;
    if (layer->complete()) {
      if (inMemory) ++platesReused_;
      if (!plate) ++platesTraced_;
      if (!plate && plateFiles_) plateFiles_->save(plateKey, *layer->plate());
      keepPlate(layer->plate());
      layer_ = std::move(layer);
      spanFirst_ = frame, spanLast_ = frame + length - 1;
      break;
    }
  }
  // Too many rays even for this frame alone: it traces the whole scene, the next tries again.
  if (!layer_) spanFirst_ = frame, spanLast_ = frame - 1;
  layerSeconds_ += secondsSince(t0);
}

ClipFrames::CameraKey ClipFrames::cameraKey() const {
  const direction::Shot& s = shots_.shots[shot_];
  return {s.position[0], s.position[1], s.position[2], s.target[0], s.target[1], s.target[2], s.fovDegrees};
}

void ClipFrames::keepPlate(const std::shared_ptr<const StillPlate>& plate) {
  const CameraKey key = cameraKey();
  plates_[key] = plate;
  plateUse_.erase(std::remove(plateUse_.begin(), plateUse_.end(), key), plateUse_.end());
  plateUse_.push_back(key);
  while (plateUse_.size() > 1 && plates_.size() * plate->bytes() > kStillPlateBudget) {
    plates_.erase(plateUse_.front());
    plateUse_.erase(plateUse_.begin());
  }
}

Image ClipFrames::render(int64_t frame, RayCounts* counts) {
  if (const size_t shot = shots_.indexAt(frame); shot != shot_) {
    camera_ = cameraOf(shots_.shots[shot], aspectOf(settings_));
    shot_ = shot;
    layer_.reset(), spanFirst_ = 0, spanLast_ = -1;  // a layer holds for its camera alone
  }
  layerFor(frame);
  const auto t0 = std::chrono::steady_clock::now();
  world_.update(clip_.pose(frame));
  updateSeconds_ += secondsSince(t0);
  return renderFrame(world_, camera_, lights_, settings_, frame, counts, nullptr, layer_.get());
}

}  // namespace animconv::render
