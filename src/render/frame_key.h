#pragma once
// What a rendered frame shows, as the frame itself records it: the animation (animation.glb's
// hash) and the render settings (renderSettingsKey: the scene's whole stage and render
// sections, the agents' places, every FrameSettings member, and the camera of the frame's shot
// in shots.json), two text chunks of every PNG. The render skips a frame whose key is the one it would write;
// the farm's mux refuses a frame set in which any frame is missing or has another key.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "direction/shots.h"
#include "render/image_io.h"
#include "render/integrator.h"
#include "scene/scene.h"

namespace animconv::render {

// Part of every frame's settings key: a frame drawn by another version is drawn again.
inline constexpr const char* kRendererVersion = "animconv-render 3";

struct FrameKey {
  std::string animation;  // "animconv:hash"
  std::string settings;   // "animconv:settings"

  bool operator==(const FrameKey&) const = default;
  // The frame's text chunks: the key, and the renderer that wrote it.
  ImageMetadata metadata() const;
};

// What a frame's pixels depend on besides the animation, hashed from one canonical JSON value:
// the scene's `stage` and `render` sections as the file writes them (so a field added to
// either changes the key without this code knowing of it; `crf` alone is left out, the
// encoder's), the agents' places (the default camera and lights are set from them), and
// every FrameSettings member (its field list, which no member can be missing from).
std::string renderSettingsKey(const scene::Scene& scene, const FrameSettings& settings);

// The settings `animconv render` draws a frame of `scene` with at this size and samples.
FrameSettings frameSettingsFor(const scene::Scene& scene, int width, int height, int spp);

// The key of every frame that `animconv render` writes of animation `animationHash` in `scene`
// with these settings (or at this size and samples).
FrameKey frameKeyFor(const std::string& animationHash, const scene::Scene& scene, const FrameSettings& settings);
FrameKey frameKeyFor(const std::string& animationHash, const scene::Scene& scene, int width, int height, int spp);

// The keys of the frames that `animconv render` writes of animation `animationHash` in `scene`
// with these settings and shots: each frame's settings also hold the camera of its shot, so
// a new shots.json draws again exactly the frames whose camera changed.
class FrameKeys {
 public:
  FrameKeys(std::string animationHash, const scene::Scene& scene, const FrameSettings& settings,
            direction::ShotList shots);
  FrameKeys(std::string animationHash, const scene::Scene& scene, int width, int height, int spp,
            direction::ShotList shots);
  FrameKey at(int64_t frame) const;
  // The animation and a digest of every shot's frames and settings: what a stretch of frames
  // shows, for keys made of many frames (the video's segments).
  std::string clipKey() const;
  // Each shot's settings key, in shot order: the still plates the clip draws through.
  const std::vector<std::string>& shotSettings() const { return settings_; }

 private:
  std::string animation_;
  direction::ShotList shots_;
  std::vector<std::string> settings_;  // per shot
};

// The key a frame on disk carries; both fields empty when it is missing, unreadable or
// carries none.
FrameKey readFrameKey(const std::filesystem::path& frame);

// Why the frame at `path` is not one of `expected`: "missing", "carries no frame key",
// "shows another animation (...)" or "was rendered with other settings (...)"; empty when it is.
std::string frameMismatch(const std::filesystem::path& path, const FrameKey& expected);

// Throws InputError naming the first frame of first..last in `framesDir` that is missing or
// not of `expected`, with what it holds and what was expected: a frame set that passes is
// complete and shows this animation at these settings and shots.
void requireFrames(const std::filesystem::path& framesDir, int64_t first, int64_t last, const FrameKeys& expected);

}  // namespace animconv::render
