#include "render/render_animation.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <future>
#include <memory>

#include <fmt/core.h>

#include "core/error.h"
#include "core/progress.h"
#include "render/animation_clip.h"
#include "render/clip_frames.h"
#include "render/frame_key.h"
#include "render/image_io.h"

namespace animconv::render {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What a render killed while writing left of frames first..last: ".00042.png.tmp-<pid>"
// (core/atomic_file.h). Only this range's: a render of other frames may be writing its own
// into the same folder (the farm's chunks).
void removeStaleTemporaries(const std::filesystem::path& dir, int64_t first, int64_t last, const std::string& ext) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t tmp = name.find(ext + ".tmp-");
    if (name.size() < 7 || name[0] != '.' || tmp != 6) continue;
    int64_t f = -1;
    if (std::from_chars(name.data() + 1, name.data() + 6, f).ec != std::errc() || f < first || f > last) continue;
    std::filesystem::remove(entry.path(), ec);
  }
}

struct FrameRange {
  int64_t first = 0, last = -1;  // inclusive
};

// The frames the first set layer makes room for: job.layerFrames, never less than the frames
// drawn, clamped to the clip. Only how long a layer serves depends on it, not a byte of any
// frame (render/clip_frames.h).
FrameRange layerFrames(const RenderJob& job, const AnimationClip& clip, FrameRange drawn) {
  if (!job.layerFrames) return drawn;
  return {std::clamp<int64_t>(job.layerFrames->first, 0, drawn.first),
          std::clamp(job.layerFrames->second, drawn.last, clip.frameCount - 1)};
}

// Writes frames in order, each while the next one renders: encoding a PNG would otherwise
// leave every core but one idle. One write at a time keeps the frames in order on disk, and
// hands each to job.onFrame in order.
class FrameWriter {
 public:
  explicit FrameWriter(const RenderJob& job) : job_(job) {}
  ~FrameWriter() {  // after an error elsewhere: let the write end, its own error unsaid
    if (writing_.valid()) writing_.wait();
  }

  // A frame already on disk, handed on after the frames before it.
  void kept(int64_t f) {
    if (!job_.onFrame) return;
    finish();
    job_.onFrame(f, nullptr, job_.width, job_.height);
  }

  void write(int64_t f, Image image, ImageMetadata metadata) {
    finish();
    writing_ = std::async(std::launch::async, [this, f, image = std::move(image), metadata = std::move(metadata)] {
      const auto path = framePath(job_.framesDir, f, job_.extension);
      if (job_.extension != ".png" || !job_.onFrame) return writeImage(path, image, metadata);
      const std::vector<uint8_t> rgb = toSrgb8(image);
      writePng(path, image.width, image.height, rgb, metadata);
      job_.onFrame(f, &rgb, image.width, image.height);
    });
  }

  // Waits for the frame being written; rethrows its error.
  void finish() {
    if (writing_.valid()) writing_.get();
  }

 private:
  const RenderJob& job_;
  std::future<void> writing_;
};

}  // namespace

std::pair<int64_t, int64_t> framesToRender(const RenderJob& job, const AnimationClip& clip) {
  const int64_t last = clip.frameCount - 1;
  if (!job.frames) return {0, last};
  if (job.frames->first > last)
    throw InputError(
        fmt::format("--frames {}:{}: the animation has frames 0 to {} only", job.frames->first, job.frames->second, last));
  return {job.frames->first, std::min(last, job.frames->second)};
}

direction::ShotList shotsOf(const RenderJob& job, const AnimationClip& clip) {
  direction::ShotList shots = direction::readShots(job.shots, job.scene);
  if (shots.frameCount != clip.frameCount || (!shots.animation.empty() && shots.animation != clip.hash))
    throw InputError(fmt::format("{}: directed for another animation ({} frames, hash '{}') than {} ({} frames, hash "
                                 "'{}'); run 'animconv direct' again",
                                 job.shots.string(), shots.frameCount, shots.animation, job.animation.string(),
                                 clip.frameCount, clip.hash));
  return shots;
}

RenderReport renderAnimation(const RenderJob& job) {
  const auto start = std::chrono::steady_clock::now();
  const scene::Scene& scene = *job.scene;
  const AnimationClip clip = AnimationClip::load(job.animation);
  RenderReport report;
  report.clipLoadSeconds = secondsSince(start);
  if (!clip.sceneName.empty() && clip.sceneName != scene.name)
    std::fprintf(stderr, "animconv: warning: %s was animated for scene '%s', rendering it in '%s'\n",
                 job.animation.string().c_str(), clip.sceneName.c_str(), scene.name.c_str());
  const direction::ShotList shots = shotsOf(job, clip);
  const auto [firstFrame, lastFrame] = framesToRender(job, clip);
  const FrameRange frames{firstFrame, lastFrame};
  const FrameSettings settings = frameSettingsFor(scene, job.width, job.height, job.spp);
  const FrameKeys keys(clip.hash, scene, settings, shots);
  removeStaleTemporaries(job.framesDir, frames.first, frames.last, job.extension);

  RayCounts rays;
  tbb::task_arena arena(job.threads > 0 ? job.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    const auto buildStart = std::chrono::steady_clock::now();
    const FrameRange room = layerFrames(job, clip, frames);
    ClipFrames drawing(scene, clip, shots, settings, room.first, room.last, job.setLayer);
    const PlateFiles plates(job.framesDir);
    drawing.keepPlatesIn(plates, keys);
    report.sceneBuildSeconds = secondsSince(buildStart);
    FrameWriter writer(job);
    ProgressReporter progress("render", frames.last - frames.first + 1, job.quiet);
    for (int64_t f = frames.first; f <= frames.last; ++f) {
      const FrameKey key = keys.at(f);
      if (readFrameKey(framePath(job.framesDir, f, job.extension)) == key) {
        ++report.skipped;
        writer.kept(f);
        progress.update();
        continue;
      }
      writer.write(f, drawing.render(f, &rays), key.metadata());
      ++report.rendered;
      progress.update();
    }
    report.setLayerSeconds = drawing.layerSeconds();
    report.updateSeconds = drawing.updateSeconds();
    report.layerBuilds = drawing.layersBuilt();
    report.platesReused = drawing.platesReused();
    report.platesRead = drawing.platesRead();
    report.platesTraced = drawing.platesTraced();
    if (drawsWithSetLayers(settings, job.setLayer)) plates.removeAllBut(keys.shotSettings());
    writer.finish();
    progress.done();
  });
  report.rays = rays.total();
  report.seconds = secondsSince(start);
  return report;
}

}  // namespace animconv::render
