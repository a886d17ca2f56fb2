#include "render/render_animation.h"

#include <tbb/task_arena.h>

#include <charconv>
#include <chrono>
#include <future>
#include <memory>
#include <cstdio>

#include <fmt/core.h>

#include "core/error.h"
#include "core/progress.h"
#include "render/animation_clip.h"
#include "render/camera.h"
#include "render/frame_key.h"
#include "render/image_io.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/set_builder.h"
#include "render/set_layer.h"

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

}  // namespace

RenderReport renderAnimation(const RenderJob& job) {
  const auto start = std::chrono::steady_clock::now();
  const scene::Scene& scene = *job.scene;
  const AnimationClip clip = AnimationClip::load(job.animation);
  RenderReport report;
  report.clipLoadSeconds = secondsSince(start);
  if (!clip.sceneName.empty() && clip.sceneName != scene.name)
    std::fprintf(stderr, "animconv: warning: %s was animated for scene '%s', rendering it in '%s'\n",
                 job.animation.string().c_str(), clip.sceneName.c_str(), scene.name.c_str());
  int64_t first = 0, last = clip.frameCount - 1;
  if (job.frames) {
    if (job.frames->first > last)
      throw InputError(fmt::format("--frames {}:{}: the animation has frames 0 to {} only", job.frames->first,
                                   job.frames->second, last));
    first = job.frames->first;
    last = std::min(last, job.frames->second);
  }

  const FrameSettings settings = frameSettingsFor(scene, job.width, job.height, job.spp);
  const FrameKey key = frameKeyFor(clip.hash, scene, settings);
  const ImageMetadata metadata = key.metadata();
  auto upToDate = [&](int64_t f) { return readFrameKey(framePath(job.framesDir, f, job.extension)) == key; };
  removeStaleTemporaries(job.framesDir, first, last, job.extension);

  RayCounts rays;
  tbb::task_arena arena(job.threads > 0 ? job.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    const auto buildStart = std::chrono::steady_clock::now();
    RenderScene world(clip, buildSet(scene.stage));
    report.sceneBuildSeconds = secondsSince(buildStart);
    glm::vec3 lo, hi;
    world.figureBounds(clip.pose(0), lo, hi);
    const float figureTop = hi.y > lo.y ? hi.y : 1.8f;
    const float aspect = static_cast<float>(job.width) / static_cast<float>(job.height);
    const CameraRig camera = cameraFor(scene, figureTop, aspect);  // fixed for the whole clip
    const LightRig lights = lightsFor(scene);
    std::unique_ptr<SetLayer> layer;  // made when the first frame is drawn, not on a full resume
    bool useLayer = job.setLayer && SetLayer::fixedBytesFor(settings) <= kSetLayerBudget;
    // A frame is written while the next one renders: encoding a PNG would otherwise leave
    // every core but one idle. One write at a time keeps the frames in order on disk.
    std::future<void> writing;
    ProgressReporter progress("render", last - first + 1, job.quiet);
    for (int64_t f = first; f <= last; ++f) {
      if (upToDate(f)) {
        ++report.skipped;
        if (job.onFrame) {
          if (writing.valid()) writing.get();  // the frames before it first: in order
          job.onFrame(f, nullptr, job.width, job.height);
        }
        progress.update();
        continue;
      }
      if (useLayer && !layer) {
        // Only set samples that a figure may shadow in these frames keep their rays.
        const auto layerStart = std::chrono::steady_clock::now();
        layer = std::make_unique<SetLayer>(world, camera, lights, settings, world.figureSpace(clip, first, last),
                                           kSetLayerBudget - SetLayer::fixedBytesFor(settings));
        if (!layer->complete()) layer.reset(), useLayer = false;  // over budget: trace the whole scene
        report.setLayerSeconds = secondsSince(layerStart);
      }
      const auto t0 = std::chrono::steady_clock::now();
      world.update(clip.pose(f));
      report.updateSeconds += secondsSince(t0);
      auto image = std::make_shared<Image>(renderFrame(world, camera, lights, settings, f, &rays, nullptr, layer.get()));
      if (writing.valid()) writing.get();
      writing = std::async(std::launch::async, [path = framePath(job.framesDir, f, job.extension), image, &metadata,
                                                &job, f] {
        if (job.extension != ".png" || !job.onFrame) return writeImage(path, *image, metadata);
        const std::vector<uint8_t> rgb = toSrgb8(*image);
        writePng(path, image->width, image->height, rgb, metadata);
        job.onFrame(f, &rgb, image->width, image->height);
      });
      ++report.rendered;
      progress.update();
    }
    if (writing.valid()) writing.get();
    progress.done();
  });
  report.rays = rays.total();
  report.seconds = secondsSince(start);
  return report;
}

}  // namespace animconv::render
