#include "render/plate_pass.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "render/camera.h"
#include "render/clip_frames.h"
#include "render/frame_key.h"
#include "render/lights.h"
#include "render/plate_files.h"
#include "render/render_scene.h"
#include "render/set_builder.h"
#include "render/set_layer.h"

namespace animconv::render {

namespace {

// A shot of each distinct plate among the frames', with the plate's key, in first appearance.
std::vector<std::pair<size_t, std::string>> distinctPlates(const RenderJob& job, const AnimationClip& clip,
                                                           const direction::ShotList& shots,
                                                           const FrameSettings& settings) {
  std::vector<std::pair<size_t, std::string>> plates;
  if (!drawsWithSetLayers(settings, job.setLayer)) return plates;
  const auto [first, last] = framesToRender(job, clip);
  const FrameKeys keys(clip.hash, *job.scene, settings, shots);
  std::set<std::string> seen;
  for (size_t i = shots.indexAt(first); i <= shots.indexAt(last); ++i) {
    const std::string key = keys.at(std::max(first, shots.shots[i].first)).settings;
    if (seen.insert(key).second) plates.emplace_back(i, key);
  }
  return plates;
}

}  // namespace

int64_t stillPlateCount(const RenderJob& job, const AnimationClip& clip) {
  const FrameSettings settings = frameSettingsFor(*job.scene, job.width, job.height, job.spp);
  return static_cast<int64_t>(distinctPlates(job, clip, shotsOf(job, clip), settings).size());
}

PlatePassReport makeStillPlates(const RenderJob& job, PlateShare share) {
  const auto start = std::chrono::steady_clock::now();
  const scene::Scene& scene = *job.scene;
  const AnimationClip clip = AnimationClip::load(job.animation);
  const direction::ShotList shots = shotsOf(job, clip);
  const FrameSettings settings = frameSettingsFor(scene, job.width, job.height, job.spp);
  PlatePassReport report;
  const PlateFiles files(job.framesDir);
  const size_t pixels = static_cast<size_t>(settings.width) * static_cast<size_t>(settings.height);

  const std::vector<std::pair<size_t, std::string>> plates = distinctPlates(job, clip, shots, settings);
  std::vector<std::pair<size_t, std::string>> toTrace;  // a shot and its plate's key
  for (size_t k = 0; k < plates.size(); ++k) {
    if (static_cast<int>(k % static_cast<size_t>(share.count)) != share.index) continue;
    if (files.has(plates[k].second, pixels, static_cast<size_t>(settings.spp))) ++report.existed;
    else toTrace.push_back(plates[k]);
  }

  if (!toTrace.empty()) {
    tbb::task_arena arena(job.threads > 0 ? job.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      // The set as the render's frames see it (render/clip_frames.h); the plate traces the set alone.
      const RenderScene world(clip, buildSet(scene.stage));
      const LightRig lights = lightsFor(scene);
      const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
      ProgressReporter progress("plates", static_cast<int64_t>(toTrace.size()), job.quiet);
      for (const auto& [i, key] : toTrace) {
        // A plates job killed while writing this plate left its temporary; its retry, the
        // plate's only writer, clears it (core/atomic_file.h).
        removeStaleTemporaries(files.pathFor(key));
        const direction::Shot& shot = shots.shots[i];
        const auto plate = traceStillPlate(world, cameraOf(shot, aspect), lights, settings);
        if (!files.save(key, *plate))
          throw Error(files.pathFor(key).string() + ": could not write the still plate");
        ++report.traced;
        progress.update();
      }
      progress.done();
    });
  }
  if (!plates.empty()) files.removeAllBut(FrameKeys(clip.hash, scene, settings, shots).shotSettings());
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace animconv::render
