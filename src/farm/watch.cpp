#include "farm/watch.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>

#include <fmt/core.h>

#include "core/progress.h"
#include "farm/farm_command.h"
#include "farm/run_status.h"
#include "farm/slurm.h"

namespace animconv::farm {

namespace {

// How often wait looks at the frames, and how often it asks Slurm.
constexpr std::chrono::milliseconds kLookEvery{500};
constexpr int kAskSlurmEvery = 4;

struct Followed {
  FarmRun run;
  std::unique_ptr<FrameCounter> frames;
};

// The counters point into the records, so they are made once the vector holds them all.
std::vector<Followed> readRuns(const std::vector<std::filesystem::path>& dirs) {
  std::vector<Followed> runs;
  for (const auto& d : dirs) runs.push_back({readFarmRun(d), nullptr});
  for (auto& f : runs) f.frames = std::make_unique<FrameCounter>(f.run);
  return runs;
}

std::vector<std::string> jobIdsOf(const std::vector<Followed>& runs) {
  std::vector<std::string> ids;
  for (const auto& f : runs) {
    if (f.run.hasPlatesJob()) ids.push_back(f.run.platesJob);
    ids.insert(ids.end(), {f.run.renderJob, f.run.muxJob});
  }
  return ids;
}

int exitCodeOf(const std::vector<RunStatus>& statuses) {
  bool failed = false, running = false;
  for (const auto& s : statuses) {
    failed = failed || s.outcome == Phase::Failed;
    running = running || s.outcome == Phase::Pending || s.outcome == Phase::Running;
  }
  return failed ? 1 : running ? kExitStillRunning : 0;
}

// A run is over when its mux has ended (made the MP4, failed, or was cancelled because a
// task failed for good).
bool over(const RunStatus& s) { return s.outcome == Phase::Done || s.outcome == Phase::Failed; }

std::string summary(const RunStatus& s) {
  const FarmRun& run = *s.run;
  if (s.outcome == Phase::Failed) return "failed: " + s.failure;
  int retried = 0;
  double taskSeconds = 0;
  for (const auto& t : s.tasks)
    if (t.state) retried += t.state->attempt > 1, taskSeconds += t.state->ended - t.state->started;
  for (const JobStatus& p : s.plates) retried += p.state && p.state->attempt > 1;
  const double wall = s.mux.state ? s.mux.state->ended - run.submittedEpoch : 0;
  // The plates array's span: its first task's start to its last task's end.
  double platesStart = 0, platesEnd = 0;
  for (const JobStatus& p : s.plates)
    if (p.state) {
      platesStart = platesStart == 0 ? p.state->started : std::min(platesStart, p.state->started);
      platesEnd = std::max(platesEnd, p.state->ended);
    }
  const std::string plates =
      platesEnd > 0 ? fmt::format(" after {} plates task{} of {:.1f} s", s.plates.size(), s.plates.size() == 1 ? "" : "s",
                                  platesEnd - platesStart)
                    : std::string();
  return fmt::format("{}: {} frames in {} tasks{} ({} retried, {:.1f} task-seconds), {:.1f} s from submit to MP4: {}",
                     run.sceneName, run.frames(), s.tasks.size(), plates, retried, taskSeconds, wall,
                     run.mp4().string());
}

}  // namespace

int printStatus(const std::vector<std::filesystem::path>& runDirs, bool everyTask) {
  std::vector<Followed> runs = readRuns(runDirs);
  const std::optional<QueueView> queue = Slurm().queue(jobIdsOf(runs));
  std::vector<RunStatus> statuses;
  for (auto& f : runs) {
    statuses.push_back(runStatus(f.run, queue, *f.frames));
    fmt::print("{}", describe(statuses.back(), everyTask));
  }
  return exitCodeOf(statuses);
}

int waitForRuns(const std::vector<std::filesystem::path>& runDirs, bool quiet) {
  std::vector<Followed> runs = readRuns(runDirs);
  int64_t total = 0;
  for (const auto& f : runs) total += f.run.frames();
  ProgressReporter progress("farm", total, quiet);
  const Slurm slurm;
  std::optional<QueueView> queue;
  int64_t shown = 0;
  std::vector<RunStatus> statuses;
  for (int look = 0;; ++look) {
    if (look % kAskSlurmEvery == 0) queue = slurm.queue(jobIdsOf(runs));
    statuses.clear();
    int64_t frames = 0;
    bool allOver = true;
    for (auto& f : runs) {
      statuses.push_back(runStatus(f.run, queue, *f.frames));
      frames += statuses.back().framesOnDisk;
      allOver = allOver && over(statuses.back());
    }
    if (frames > shown) progress.update(frames - shown), shown = frames;
    // Ask Slurm once more before believing that everything ended: a state file can say
    // "done" a moment before the job leaves the queue, never the other way round.
    if (allOver && look % kAskSlurmEvery == 0) break;
    if (allOver) look = kAskSlurmEvery - 1;
    std::this_thread::sleep_for(kLookEvery);
  }
  progress.done();
  for (const auto& s : statuses) fmt::print("{}\n", summary(s));
  return exitCodeOf(statuses) == 0 ? 0 : 1;
}

}  // namespace animconv::farm
