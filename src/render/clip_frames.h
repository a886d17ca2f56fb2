#pragma once
// One clip's frames as `animconv render` draws them: the animation's Embree scene in the
// scene's set, each frame seen by the camera of its shot (shots.json), the lights, and the set
// layers (render/set_layer.h) that spare each frame the still set. renderAnimation draws
// through it, and so do the benches, so what they time is what a render does.
//
// A layer holds for one still camera, so it serves a span of consecutive frames within one
// shot; it keeps rays only for the set samples that a figure may shadow during its span. When
// the rays of a span outgrow the layer's budget, the span is halved until they fit; a frame
// that cannot fit alone is traced against the whole scene. None of this changes a frame's bytes: a layer's frame does not depend on the span
// it was built for (tested), so any split of a clip into chunks (`--frames A:B`) gives the
// frames that rendering it whole gives. The still plate of each camera (render/still_plate.h)
// outlives its layers: a later shot of the same camera (a cut back to a camera setup) builds
// only the layer's per-sample part.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>

#include "direction/shots.h"
#include "render/animation_clip.h"
#include "render/camera.h"
#include "render/frame_key.h"
#include "render/plate_files.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/still_plate.h"
#include "scene/scene.h"

namespace animconv::render {

class SetLayer;

// The most memory the set layer may take; above it frames trace the whole scene, which gives
// the image with the same expectation (and more grain on the set) more slowly.
inline constexpr size_t kSetLayerBudget = size_t{384} << 20;
// The most memory the still plates of a clip's cameras may take together; past it the plate of
// the camera drawn longest ago is let go (and traced again if its camera returns).
inline constexpr size_t kStillPlateBudget = size_t{256} << 20;

// Whether frames at these settings are drawn through set layers (and so need still plates):
// not when even a layer's per-sample part would pass its budget.
bool drawsWithSetLayers(const FrameSettings& settings, bool setLayer = true, size_t layerBudget = kSetLayerBudget);

class ClipFrames {
 public:
  // Frames first..last of `clip` in `scene`'s set, filmed by `shots` (which must cover them);
  // `setLayer` false traces every frame against the whole scene. Nothing is traced until the
  // first frame is drawn.
  ClipFrames(const scene::Scene& scene, const AnimationClip& clip, direction::ShotList shots,
             const FrameSettings& settings, int64_t first, int64_t last, bool setLayer = true,
             size_t layerBudget = kSetLayerBudget);
  ~ClipFrames();
  ClipFrames(const ClipFrames&) = delete;
  ClipFrames& operator=(const ClipFrames&) = delete;

  // Frame f's image, f in first..last; the scene is posed for it, the camera set to its shot's,
  // and a set layer built when f leaves the last one's span. Frames go in increasing order for
  // the layers to serve spans.
  Image render(int64_t frame, RayCounts* counts = nullptr);

  RenderScene& world() { return world_; }
  // The camera of the last frame drawn (of the first shot before any).
  const CameraRig& camera() const { return camera_; }
  const LightRig& lights() const { return lights_; }
  const FrameSettings& settings() const { return settings_; }
  // The layer serving the last frame drawn (null: the whole scene was traced).
  const SetLayer* layer() const { return layer_.get(); }
  // Seconds spent building set layers and updating the scene, so far.
  double layerSeconds() const { return layerSeconds_; }
  double updateSeconds() const { return updateSeconds_; }
  int layersBuilt() const { return layersBuilt_; }
  // Layers that took their camera's still plate from an earlier one instead of tracing it.
  int platesReused() const { return platesReused_; }
  // Plates are read from and written to `files` under each shot's settings key (`keys`), so
  // that another render of the camera reads the plate instead of tracing it; both must outlive
  // the clip's frames.
  void keepPlatesIn(const PlateFiles& files, const FrameKeys& keys) {
    plateFiles_ = &files;
    plateKeys_ = &keys;
  }
  // Layers whose still plate was read from a file an earlier render wrote.
  int platesRead() const { return platesRead_; }
  // Layers that traced their still plate (no earlier layer or file had it).
  int platesTraced() const { return platesTraced_; }

 private:
  void layerFor(int64_t frame);

  const AnimationClip& clip_;
  direction::ShotList shots_;
  FrameSettings settings_;
  int64_t first_, last_;
  bool useLayer_;
  size_t layerBudget_;
  RenderScene world_;
  CameraRig camera_;
  size_t shot_ = 0;  // the shot camera_ is of
  LightRig lights_;
  std::unique_ptr<SetLayer> layer_;
  int64_t spanFirst_ = 0, spanLast_ = -1;  // the frames layer_ serves (none yet)
  double layerSeconds_ = 0, updateSeconds_ = 0;
  int layersBuilt_ = 0, platesReused_ = 0, platesRead_ = 0, platesTraced_ = 0;
  const PlateFiles* plateFiles_ = nullptr;
  const FrameKeys* plateKeys_ = nullptr;
  // The still plates by camera (the shot's position, target and field of view), and the order
  // they were last used in, oldest first.
  using CameraKey = std::array<double, 7>;
  std::map<CameraKey, std::shared_ptr<const StillPlate>> plates_;
  std::vector<CameraKey> plateUse_;
  CameraKey cameraKey() const;
  void keepPlate(const std::shared_ptr<const StillPlate>& plate);
};

}  // namespace animconv::render
