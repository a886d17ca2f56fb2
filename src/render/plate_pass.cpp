#include "render/plate_pass.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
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

// A unit of a pass's work: rows first..end-1 of the plate of plates[plate] (all its rows:
// the whole plate, written as one file; fewer: a band, docs/farm.md).
struct PlateWork {
  size_t plate = 0;
  int first = 0, end = 0;
};

// Share `index` of `count`: the plates' rows laid end to end and cut into `count` even runs,
// so that the tasks of a plates array share the work evenly, more tasks than plates too.
// Each run holds whole plates and at most a band at either end; with one share, every
// plate whole.
std::vector<PlateWork> workOf(size_t plates, int height, PlateShare share) {
  const auto rows = static_cast<int64_t>(plates) * height;
  const int64_t from = rows * share.index / share.count, to = rows * (share.index + 1) / share.count;
  std::vector<PlateWork> work;
  for (size_t k = 0; k < plates; ++k) {
    const int64_t top = static_cast<int64_t>(k) * height;
    const int64_t first = std::max(from, top) - top, end = std::min(to, top + height) - top;
    if (first < end) work.push_back({k, static_cast<int>(first), static_cast<int>(end)});
  }
  return work;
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

  const std::vector<std::pair<size_t, std::string>> plates = distinctPlates(job, clip, shots, settings);
  const auto spp = static_cast<size_t>(settings.spp);
  std::vector<PlateWork> toTrace;
  for (const PlateWork& w : workOf(plates.size(), settings.height, share)) {
    if (files.hasBand(plates[w.plate].second, settings.width, settings.height, w.first, w.end, spp)) ++report.existed;
    else toTrace.push_back(w);
  }

  if (!toTrace.empty()) {
    tbb::task_arena arena(job.threads > 0 ? job.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      // The set as the render's frames see it (render/clip_frames.h); the plate traces the set alone.
      const RenderScene world(clip, buildSet(scene.stage));
      const LightRig lights = lightsFor(scene);
      const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
      ProgressReporter progress("plates", static_cast<int64_t>(toTrace.size()), job.quiet);
      for (const PlateWork& w : toTrace) {
        const auto& [shotIndex, key] = plates[w.plate];
        const bool whole = w.first == 0 && w.end == settings.height;
        const std::filesystem::path path = whole ? files.pathFor(key) : files.bandPathFor(key, w.first, w.end);
        // A plates job killed while writing this plate left its temporary; its retry, the
        // plate's only writer, clears it (core/atomic_file.h).
        removeStaleTemporaries(path);
        const CameraRig camera = cameraOf(shots.shots[shotIndex], aspect);
        const auto traced = traceStillPlateRows(world, camera, lights, settings, w.first, w.end);
        const bool saved = whole ? files.save(key, *traced) : files.saveBand(key, settings.width, w.first, w.end, *traced);
        if (!saved) throw Error(path.string() + ": could not write the still plate");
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
