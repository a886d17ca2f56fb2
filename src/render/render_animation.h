#pragma once
// The render stage: every frame of animation.glb in the scene's set, seen by the camera of the
// frame's shot (shots.json), written as frames/NNNNN.png. A frame already on disk that shows
// this animation with these settings and this camera (its metadata says so) is skipped, so a
// killed render resumes where it stopped.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>
#include <optional>
#include <string>
#include <utility>

#include "render/animation_clip.h"
#include "render/frame_files.h"
#include "render/render_size.h"
#include "direction/shots.h"
#include "scene/scene.h"

namespace animconv::render {

// What to render; its size and samples are a RenderSize (render_size.h).
struct RenderJob : RenderSize {
  explicit RenderJob(RenderSize size = {}) : RenderSize(size) {}
  const scene::Scene* scene = nullptr;
  std::filesystem::path animation;                    // animation.glb
  std::filesystem::path shots;                        // shots.json (animconv direct)
  std::filesystem::path framesDir;                    // <run>/frames
  std::optional<std::pair<int64_t, int64_t>> frames;  // inclusive; clamped to the clip
  // The frames whose figures the first set layer makes room for (default: `frames`). A chunk
  // of a longer clip may pass the clip's frames; its frames are the whole render's bytes
  // either way (render/clip_frames.h), this only sets how long a layer serves.
  std::optional<std::pair<int64_t, int64_t>> layerFrames;
  int threads = 0;                                    // 0: all cores
  bool quiet = false;
  std::string extension = ".png";                     // or ".exr" (linear half float)
  bool setLayer = true;                               // trace the still set once per shot (or span)
  // Called in frame order for every frame of the range once it is on disk: with its 8-bit
  // sRGB pixels when it was rendered now, with null when it was already there (PNG only).
  std::function<void(int64_t frame, const std::vector<uint8_t>* rgb, int width, int height)> onFrame;
};

struct RenderReport {
  int64_t rendered = 0, skipped = 0;
  double seconds = 0, updateSeconds = 0;              // whole run; scene updates alone
  // What a render pays besides its frames: reading animation.glb, building the Embree scenes,
  // building the set layers (one at least per shot with a frame to draw).
  double clipLoadSeconds = 0, sceneBuildSeconds = 0, setLayerSeconds = 0;
  int64_t layerBuilds = 0;                            // set layers traced (render/clip_frames.h)
  int64_t platesReused = 0;                           // of which took their camera's still plate from an earlier one
  int64_t platesRead = 0;                             // of which read it from plates/ (an earlier render's)
  int64_t platesTraced = 0;                           // layers that traced their plate (and wrote it to plates/)
  uint64_t rays = 0;
};

RenderReport renderAnimation(const RenderJob& job);

// What a render job reads before it draws, shared by the passes over its frames
// (render/plate_pass.h): the frames it draws (job.frames clamped to the clip, first..last
// inclusive; InputError when they start past its end), and shots.json, which must have been
// directed for this animation.
std::pair<int64_t, int64_t> framesToRender(const RenderJob& job, const AnimationClip& clip);
direction::ShotList shotsOf(const RenderJob& job, const AnimationClip& clip);

}  // namespace animconv::render
