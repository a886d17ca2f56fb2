#include "farm/submit.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <future>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "farm/job_scripts.h"
#include "farm/process.h"
#include "farm/run_status.h"
#include "farm/slurm.h"
#include "render/animation_clip.h"
#include "render/clip_frames.h"
#include "render/frame_key.h"
#include "render/plate_pass.h"
#include "render/render_size.h"
#include "scene/scene.h"

namespace animconv::farm {

namespace fs = std::filesystem;

namespace {

// The stages before the render of one scene may take a while for a long conversation.
constexpr std::chrono::hours kPrepareLimit{1};

struct Planned {
  scene::Scene scene;
  FarmRun run;
};

fs::path runFolderFor(const SubmitRequest& r, const scene::Scene& s) {
  fs::path dir = r.outDir.empty() ? fs::path("render") / s.name : r.scenes.size() == 1 ? r.outDir : r.outDir / s.name;
  return fs::absolute(dir).lexically_normal();
}

void stampNow(FarmRun& run) {
  const auto now = std::chrono::system_clock::now();
  run.submittedEpoch = std::chrono::duration<double>(now.time_since_epoch()).count();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  run.submitted = text;
}

// Every scene loads (the check `animconv check` makes), names a run folder of its own.
std::vector<Planned> planScenes(const SubmitRequest& r) {
  std::vector<Planned> planned;
  std::set<fs::path> folders;
  for (const fs::path& path : r.scenes) {
    Planned p{scene::loadScene(path), {}};
    p.run.scene = fs::absolute(path).lexically_normal();
    p.run.sceneName = p.scene.name;
    p.run.runDir = runFolderFor(r, p.scene);
    if (!folders.insert(p.run.runDir).second)
      throw InputError(fmt::format("{}: two scenes of the batch would render into {} (scenes named '{}')",
                                   path.string(), p.run.runDir.string(), p.scene.name));
    const render::RenderSize size = render::renderSizeFor(p.scene, r.preview, r.resolution, r.spp);
    p.run.width = size.width, p.run.height = size.height, p.run.spp = size.spp;
    p.run.preview = r.preview;
    p.run.retries = r.retries;
    planned.push_back(std::move(p));
  }
  return planned;
}

// A folder whose earlier farm run still has jobs in the queue is not submitted to again:
// two sets of tasks would draw the same frames.
void refuseActiveRun(const fs::path& runDir, const Slurm& slurm) {
  if (!fs::exists(farmRecordPath(runDir))) return;
  FarmRun old;
  try {
    old = readFarmRun(runDir);
  } catch (const Error&) {
    return;  // not a record we can follow: nothing of ours to protect
  }
  std::vector<std::string> jobs{old.renderJob, old.muxJob};
  if (old.hasPlatesJob()) jobs.push_back(old.platesJob);
  const std::optional<QueueView> queue = slurm.queue(jobs);
  if (!queue) throw Error(fmt::format("{}: cannot tell whether its farm run is still going: squeue does not answer",
                                      runDir.string()));
  for (const auto& [id, job] : *queue)
    if (isOurs(old, job) && !hasEnded(job.state))
      throw InputError(fmt::format("{}: the farm run submitted {} is still going (jobs {}): wait for it with "
                                   "'animconv farm wait {}' or cancel it with 'scancel {}'",
                                   runDir.string(), old.submitted, fmt::join(jobs, ", "), runDir.string(),
                                   fmt::join(jobs, " ")));
}

// `animconv run SCENE --stop-before render` for every scene, at most as many at once as
// there are cores; the first failure is thrown with the stage's own message.
void prepareScenes(std::vector<Planned>& planned, const SubmitRequest& r) {
  for (Planned& p : planned)
    p.run.prepare = {r.animconv.string(), "run", p.run.scene.string(), "--out", p.run.runDir.string(),
                     "--stop-before", r.firstFarmStage, "--quiet"};
  const size_t parallel = std::max(1u, std::thread::hardware_concurrency());
  std::vector<ProcessResult> results(planned.size());
  for (size_t start = 0; start < planned.size(); start += parallel) {
    std::vector<std::future<ProcessResult>> running;
    for (size_t i = start; i < std::min(planned.size(), start + parallel); ++i)
      running.push_back(std::async(std::launch::async, runProcess, planned[i].run.prepare, kPrepareLimit));
    for (size_t i = 0; i < running.size(); ++i) results[start + i] = running[i].get();
  }
  for (size_t i = 0; i < planned.size(); ++i) {
    const ProcessResult& res = results[i];
    if (res.ok()) continue;
    const std::string what = fmt::format("{}: the stages before {} failed{}: {}", planned[i].run.scene.string(),
                                         r.firstFarmStage, res.timedOut ? " (time limit)" : "", res.message());
    if (res.exitCode == 2) throw InputError(what);
    throw Error(what);
  }
}

// The clip's frames (the animation's, cut to --frames as the render cuts them) in chunks,
// with each chunk's render command, the plates tasks' (at most plateTasks) and the mux's.
void planJobs(Planned& p, const SubmitRequest& r, int plateTasks) {
  FarmRun& run = p.run;
  const render::AnimationClip clip = render::AnimationClip::load(run.runDir / "animation.glb");
  run.first = 0, run.last = clip.frameCount - 1;
  if (r.frames) {
    if (r.frames->first > run.last)
      throw InputError(fmt::format("--frames {}:{}: the animation of {} has frames 0 to {} only", r.frames->first,
                                   r.frames->second, run.scene.string(), run.last));
    run.first = r.frames->first;
    run.last = std::min(run.last, r.frames->second);
  }
  const std::string size = fmt::format("{}x{}", run.width, run.height), spp = std::to_string(run.spp);
  const std::string clipFrames = fmt::format("{}:{}", run.first, run.last);
  // Each task encodes the video segments of its chunk as it draws them, those it shares with
  // the chunks beside it too when it draws its part last (docs/farm.md).
  for (const Chunk& c : cutIntoChunks(run.first, run.last, r.chunking)) {
    std::vector<std::string> command{r.animconv.string(), "render", run.scene.string(), "--out", run.runDir.string(),
                                     "--frames", fmt::format("{}:{}", c.first, c.last), "--set-layer-frames", clipFrames,
                                     "--encode-segments", clipFrames, "--resolution", size, "--spp", spp};
    if (run.preview) command.push_back("--preview");  // the encoder's preset
    run.chunks.push_back({c, command});
  }
  // A plates array traces the still plates before the render tasks, which all start at once
  // and would each trace their shots' plates: as many tasks as there are chunks (the nodes
  // the user means to give), each an even share of the plates' rows, but no more than
  // plateTasks (plateTasksFor) nor kPlateTasksPerPlate a plate; none when the clip draws no
  // set layer (render/clip_frames.h), and none for one chunk, whose one task traces every
  // plate as soon as an array would.
  render::RenderJob job(render::RenderSize{run.width, run.height, run.spp});
  job.scene = &p.scene;
  job.animation = run.runDir / "animation.glb";
  job.shots = run.runDir / "shots.json";
  job.frames = {run.first, run.last};
  const int64_t plates = render::stillPlateCount(job, clip);
  const int64_t shares =
      run.chunks.size() == 1 || plates == 0
          ? 0
          : std::min<int64_t>({kPlateTasksPerPlate * plates, static_cast<int64_t>(run.chunks.size()), plateTasks});
  for (int64_t i = 0; i < shares; ++i)
    run.platesCommands.push_back({r.animconv.string(), "render", run.scene.string(), "--out", run.runDir.string(),
                                  "--plates-only", "--plate-share", fmt::format("{}/{}", i, shares), "--frames",
                                  clipFrames, "--resolution", size, "--spp", spp});
  run.muxCommand = {r.animconv.string(), "mux", run.scene.string(), "--out", run.runDir.string(),
                    "--verify-frames", "--resolution", size, "--spp", spp};
  if (run.preview) run.muxCommand.push_back("--preview");
  if (r.frames) run.muxCommand.insert(run.muxCommand.end(), {"--frames", fmt::format("{}:{}", run.first, run.last)});
}

void writeScript(const fs::path& path, const std::string& text) {
  writeFileAtomic(path, text);
  ::chmod(path.c_str(), 0755);
}

// What an earlier submission left that would mislead `farm status` about this one.
void clearEarlierRecord(const FarmRun& run) {
  std::error_code ec;
  fs::remove(farmRecordPath(run.runDir), ec);
  fs::remove_all(run.tasksDir(), ec);
  fs::remove(run.muxState(), ec);
  fs::remove_all(run.platesDir(), ec);
}

std::vector<std::string> siteOptions(const SubmitRequest& r) {
  std::vector<std::string> options;
  if (!r.partition.empty()) options.push_back("--partition=" + r.partition);
  options.insert(options.end(), r.sbatchArgs.begin(), r.sbatchArgs.end());
  return options;
}

// --dependency on each of these tasks ("12_0"), not on their array: Slurm keeps an array's
// worst exit code of any attempt, so afterok:ARRAY would stay failed after a retried task
// succeeded.
std::string afterEach(const std::vector<std::string>& tasks) {
  std::string dependency = "--dependency=afterok";
  for (const std::string& t : tasks) dependency += ":" + t;
  return dependency;
}

void submitScene(FarmRun& run, const SubmitRequest& r, const Slurm& slurm, std::vector<std::string>& submitted) {
  clearEarlierRecord(run);
  fs::create_directories(run.logsDir());
  fs::create_directories(run.tasksDir());
  const std::vector<std::string> site = siteOptions(r);
  const std::string chdir = "--chdir=" + fs::current_path().string();
  stampNow(run);

  // The plates array, retried as the render tasks are (so requeued too), before the render
  // array that waits for every one of its tasks.
  if (run.hasPlatesJob()) {
    fs::create_directories(run.platesDir());
    writeScript(run.platesScript(), platesScript(run));
    run.platesSbatch = {"--job-name=animconv-plates-" + run.sceneName,
                        fmt::format("--array=0-{}", run.platesTasks() - 1),
                        "--output=" + (run.logsDir() / "plates-%A_%a.log").string(), "--open-mode=append", "--requeue",
                        chdir};
    run.platesSbatch.insert(run.platesSbatch.end(), site.begin(), site.end());
    run.platesSbatch.push_back(run.platesScript().string());
    run.platesJob = slurm.submit(run.platesSbatch);
    submitted.push_back(run.platesJob);
  }

  writeScript(run.renderScript(), renderScript(run));
  run.renderSbatch = {"--job-name=animconv-render-" + run.sceneName,
                      fmt::format("--array=0-{}", run.chunks.size() - 1),
                      "--output=" + (run.logsDir() / "render-%A_%a.log").string(),
                      "--open-mode=append",
                      "--requeue",
                      chdir};
  // A failed plates task cancels the render tasks, instead of leaving them pending for ever.
  if (run.hasPlatesJob()) {
    std::vector<std::string> plates;
    for (int t = 0; t < run.platesTasks(); ++t) plates.push_back(run.platesTaskJobId(t));
    run.renderSbatch.insert(run.renderSbatch.end(), {afterEach(plates), "--kill-on-invalid-dep=yes"});
  }
  run.renderSbatch.insert(run.renderSbatch.end(), site.begin(), site.end());
  run.renderSbatch.push_back(run.renderScript().string());
  run.renderJob = slurm.submit(run.renderSbatch);
  submitted.push_back(run.renderJob);

  std::vector<std::string> tasks;
  for (const ChunkJob& c : run.chunks) tasks.push_back(run.taskJobId(c.chunk.task));
  const std::string dependency = afterEach(tasks);
  writeScript(run.muxScript(), muxScript(run));
  run.muxSbatch = {"--job-name=animconv-mux-" + run.sceneName, dependency, "--kill-on-invalid-dep=yes",
                   "--output=" + (run.logsDir() / "mux-%j.log").string(), chdir};
  run.muxSbatch.insert(run.muxSbatch.end(), site.begin(), site.end());
  run.muxSbatch.push_back(run.muxScript().string());
  run.muxJob = slurm.submit(run.muxSbatch);
  submitted.push_back(run.muxJob);
}

}  // namespace

// The plates array's bound when the submit names none: a task for each node that responds
// now, since only tasks on nodes of their own trace at once. With one node responding there
// is no array: the render tasks share its cores, so an array before them would trace no
// sooner than they do and only add a job's start and the scheduler's gap; the first task to
// need a plate traces it and the later ones read it (two tasks running at once on the node
// may each trace a plate of a shot they share). One task when sinfo does not answer or no
// node responds (the nodes that will run the tasks are not known).
int plateTasksFor(std::optional<int> respondingNodes) {
  if (!respondingNodes || *respondingNodes <= 0) return 1;
  return *respondingNodes == 1 ? 0 : *respondingNodes;
}

std::vector<FarmRun> submitBatch(const SubmitRequest& r) {
  if (r.scenes.empty()) throw InputError("farm submit: no scene given");
  std::vector<Planned> planned = planScenes(r);
  const Slurm slurm;
  slurm.probe(siteOptions(r));
  for (const Planned& p : planned) refuseActiveRun(p.run.runDir, slurm);
  const std::string retryBy = slurm.requeuesExit(kRequeueExit) ? "requeue" : "in-place";
  prepareScenes(planned, r);
  const int plateTasks = r.plateTasks >= 0 ? r.plateTasks : plateTasksFor(slurm.respondingNodes(r.partition));
  for (Planned& p : planned) {
    p.run.retryBy = retryBy;
    planJobs(p, r, plateTasks);
  }

  std::vector<std::string> submitted;
  try {
    for (Planned& p : planned) submitScene(p.run, r, slurm, submitted);
    for (const Planned& p : planned) writeFarmRun(p.run);
  } catch (...) {
    try {
      slurm.cancel(submitted);
    } catch (const Error& e) {
      fmt::print(stderr, "animconv: could not cancel jobs {}: {}\n", fmt::join(submitted, " "), e.what());
    }
    for (const Planned& p : planned) clearEarlierRecord(p.run);
    throw;
  }
  std::vector<FarmRun> runs;
  for (Planned& p : planned) runs.push_back(std::move(p.run));
  return runs;
}

}  // namespace animconv::farm
