#include "farm/farm_command.h"

#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "core/command_line.h"
#include "core/error.h"
#include "core/progress.h"
#include "farm/submit.h"
#include "farm/watch.h"

namespace animconv::farm {

namespace fs = std::filesystem;

namespace {

// Frames per task when the command line gives no chunking: a task's setup (starting the
// program, reading the animation, building the Embree scenes and the set layer) stays a
// small share of its work at the scene's own quality (docs/farm.md, the scaling model).
constexpr int64_t kDefaultFramesPerTask = 100;

struct SubmitOptions {
  std::vector<std::string> scenes;
  std::string outDir, frames, resolution, partition;
  int chunks = 0, spp = 0, retries = 2, plateTasks = -1;
  int64_t framesPerTask = 0;
  bool preview = false, wait = false, quiet = false;
  std::vector<std::string> sbatchArgs;
};

struct WatchOptions {
  std::vector<std::string> runDirs;
  bool everyTask = false, quiet = false;
};

int submit(const SubmitOptions& o) {
  ProgressReporter::setQuietByDefault(o.quiet);
  SubmitRequest r;
  for (const auto& s : o.scenes) r.scenes.emplace_back(s);
  r.outDir = o.outDir;
  r.chunking = o.chunks > 0 ? Chunking{o.chunks, 0}
                            : Chunking{0, o.framesPerTask > 0 ? o.framesPerTask : kDefaultFramesPerTask};
  if (!o.frames.empty()) r.frames = parseFrameRange(o.frames);
  if (!o.resolution.empty()) r.resolution = parseResolution(o.resolution);
  if (o.spp > 0) r.spp = o.spp;
  r.preview = o.preview;
  r.partition = o.partition;
  r.sbatchArgs = o.sbatchArgs;
  r.retries = o.retries;
  r.plateTasks = o.plateTasks;
  r.quiet = o.quiet;
  r.animconv = fs::read_symlink("/proc/self/exe");
  const std::vector<FarmRun> runs = submitBatch(r);
  std::vector<fs::path> dirs;
  for (const FarmRun& run : runs) {
    const std::string plates =
        run.hasPlatesJob()
            ? fmt::format("plates job {} ({} task{}), ", run.platesJob, run.platesTasks(), run.platesTasks() == 1 ? "" : "s")
            : std::string();
    fmt::print("{}: {}render job {} ({} tasks, frames {}:{} at {}x{}, {} spp), mux job {}; {}\n", run.sceneName, plates,
               run.renderJob, run.chunks.size(), run.first, run.last, run.width, run.height, run.spp, run.muxJob,
               farmRecordPath(run.runDir).string());
    dirs.push_back(run.runDir);
  }
  std::fflush(stdout);
  return o.wait ? waitForRuns(dirs, o.quiet) : kExitOk;
}

std::vector<fs::path> pathsOf(const std::vector<std::string>& dirs) { return {dirs.begin(), dirs.end()}; }

}  // namespace

void addFarmCommand(CLI::App& app, int& exitCode) {
  auto* farm = app.add_subcommand("farm", "Render scenes on a Slurm cluster: job arrays of frame chunks and a mux per scene");
  farm->require_subcommand(1);

  auto so = std::make_shared<SubmitOptions>();
  auto* submitCmd = farm->add_subcommand(
      "submit", "Run the stages before the render here, then submit each scene's render chunks and its mux to Slurm");
  submitCmd->add_option("scene", so->scenes, "Scene files; several make a batch")->required();
  submitCmd->add_option("--out", so->outDir,
                        "Run folder (default render/<scene name>/); with several scenes, DIR/<scene name>/ each");
  auto* chunks = submitCmd->add_option("--chunks", so->chunks, "Cut each clip into this many tasks")->check(CLI::Range(1, 100000));
  submitCmd->add_option("--frames-per-task", so->framesPerTask,
                        fmt::format("Frames each task renders (default {})", kDefaultFramesPerTask))
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40))
      ->excludes(chunks);
  submitCmd->add_option("--frames", so->frames, "Only frames FIRST:LAST (inclusive)");
  submitCmd->add_option("--resolution", so->resolution, "Image size WIDTHxHEIGHT (default: the scene's)");
  submitCmd->add_option("--spp", so->spp, "Samples per pixel (default: the scene's)")->check(CLI::Range(1, 1024));
  submitCmd->add_flag("--preview", so->preview, "Small and fast: 640x360, 1 sample per pixel, a fast encode");
  submitCmd->add_option("--partition", so->partition, "Slurm partition for every job");
  submitCmd->add_option("--sbatch-arg", so->sbatchArgs,
                        "An sbatch option for every job, e.g. --sbatch-arg=--time=2:00:00 (repeatable)")
      ->allow_extra_args(false);
  submitCmd->add_option("--retries", so->retries, "Retries of a failed task, each resuming from its frames (default 2)")
      ->check(CLI::Range(0, 100));
  submitCmd->add_option("--plate-tasks", so->plateTasks,
                        "Trace the still plates in at most this many tasks before the render tasks; 0: the render "
                        "tasks trace their own (default: as many as the partition has responding nodes, 0 when one "
                        "responds, 1 when sinfo does not answer; never more than the plates or the chunks, none for "
                        "one chunk)")
      ->check(CLI::Range(0, 100000));
  submitCmd->add_flag("--wait", so->wait, "Then wait as `farm wait` does");
  submitCmd->add_flag("--quiet,-q", so->quiet, "No progress output");
  submitCmd->callback([so, &exitCode] { exitCode = submit(*so); });

  auto st = std::make_shared<WatchOptions>();
  auto* statusCmd = farm->add_subcommand(
      "status", "Frames on disk, tasks pending/running/done/failed and the MP4 of each run folder; "
                "exits 0 when every MP4 is made, 1 when a run failed, 3 while any still runs");
  statusCmd->add_option("dir", st->runDirs, "Run folders (with farm.json)")->required();
  statusCmd->add_flag("--tasks", st->everyTask, "List every task, done ones too");
  statusCmd->callback([st, &exitCode] { exitCode = printStatus(pathsOf(st->runDirs), st->everyTask); });

  auto wt = std::make_shared<WatchOptions>();
  auto* waitCmd = farm->add_subcommand(
      "wait", "A progress bar over every frame of the runs until each mux has ended; exits 1 if any failed");
  waitCmd->add_option("dir", wt->runDirs, "Run folders (with farm.json)")->required();
  waitCmd->add_flag("--quiet,-q", wt->quiet, "No progress bar; only the summary");
  waitCmd->callback([wt, &exitCode] { exitCode = waitForRuns(pathsOf(wt->runDirs), wt->quiet); });
}

}  // namespace animconv::farm
