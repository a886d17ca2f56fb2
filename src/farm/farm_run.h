#pragma once
// farm.json: what `animconv farm submit` sent to Slurm for one run folder — the scene, the
// render settings, the chunks with their frame ranges, the job ids and the exact commands —
// so that `farm status` and `farm wait` (and a person) can follow the run without Slurm's
// accounting, which forgets a finished job after MinJobAge.
//
// A run folder's farm files:
//   farm.json                          this record
//   farm/plates.sbatch, farm/render.sbatch, farm/mux.sbatch the batch scripts the jobs run
//   farm/logs/plates-<job>_<task>.log  each plates task's log (every attempt, appended)
//   farm/logs/render-<job>_<task>.log  each render task's log (every attempt, appended)
//   farm/logs/mux-<job>.log            the mux job's log
//   farm/tasks/<task>.json             what each task last did (farm/task_state.h)
//   farm/tasks/<task>.render.json      the last attempt's `render --report`
//   farm/plates/<task>.json, farm/plates/<task>.render.json  the same of each plates task
//   farm/mux.json                      what the mux job did
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "farm/chunks.h"

namespace animconv::farm {

struct ChunkJob {
  Chunk chunk;
  std::vector<std::string> command;   // the `animconv render ... --frames A:B` it runs
};

struct FarmRun {
  std::filesystem::path runDir;       // absolute
  std::filesystem::path scene;        // the scene file, absolute
  std::string sceneName;
  std::string submitted;              // UTC, ISO 8601
  double submittedEpoch = 0;          // the same instant, seconds since 1970 (for latencies)
  int width = 0, height = 0, spp = 0;
  bool preview = false;
  int64_t first = 0, last = 0;        // the clip's frames
  int retries = 0;                    // attempts a task may take after its first
  std::string retryBy;                // "requeue" (RequeueExit=75) or "in-place"
  std::vector<std::string> prepare;   // the command that ran the stages before the render
  // The plates array (`render --plates-only --plate-share i/N`), which the render tasks wait
  // for so that they read the still plates instead of each tracing them: task i traces share
  // i of the clip's plates, as many tasks as there are plates, chunks or responding nodes,
  // whichever is fewest (farm/submit.cpp). No job when the clip draws no set layer (so needs
  // no plate), when it is one chunk, or when one node responds: the render tasks then trace
  // the plates themselves.
  std::vector<std::vector<std::string>> platesCommands;
  std::string platesJob;              // the plates array's job id
  std::vector<std::string> platesSbatch;
  std::string renderJob;              // the array's job id
  std::vector<std::string> renderSbatch;
  std::vector<ChunkJob> chunks;
  std::string muxJob;
  std::vector<std::string> muxSbatch;
  std::vector<std::string> muxCommand;

  int64_t frames() const { return last - first + 1; }
  bool hasPlatesJob() const { return !platesCommands.empty(); }
  int platesTasks() const { return static_cast<int>(platesCommands.size()); }
  std::filesystem::path platesScript() const { return runDir / "farm" / "plates.sbatch"; }
  std::filesystem::path renderScript() const { return runDir / "farm" / "render.sbatch"; }
  std::filesystem::path muxScript() const { return runDir / "farm" / "mux.sbatch"; }
  std::filesystem::path logsDir() const { return runDir / "farm" / "logs"; }
  std::filesystem::path tasksDir() const { return runDir / "farm" / "tasks"; }
  std::filesystem::path taskLog(int task) const;
  std::filesystem::path muxLog() const;
  std::filesystem::path platesLog(int task) const;
  std::filesystem::path platesDir() const { return runDir / "farm" / "plates"; }
  std::filesystem::path platesState(int task) const { return platesDir() / (std::to_string(task) + ".json"); }
  std::filesystem::path platesReport(int task) const { return platesDir() / (std::to_string(task) + ".render.json"); }
  std::filesystem::path taskState(int task) const { return tasksDir() / (std::to_string(task) + ".json"); }
  std::filesystem::path taskReport(int task) const { return tasksDir() / (std::to_string(task) + ".render.json"); }
  std::filesystem::path muxState() const { return runDir / "farm" / "mux.json"; }
  std::filesystem::path mp4() const { return runDir / (sceneName + ".mp4"); }
  // "12_3": Slurm's name for task 3 of array job 12.
  std::string taskJobId(int task) const { return renderJob + "_" + std::to_string(task); }
  std::string platesTaskJobId(int task) const { return platesJob + "_" + std::to_string(task); }
};

std::filesystem::path farmRecordPath(const std::filesystem::path& runDir);  // <run>/farm.json

void writeFarmRun(const FarmRun& run);
// Throws InputError when the folder has no farm.json, Error when it is not one.
FarmRun readFarmRun(const std::filesystem::path& runDir);

}  // namespace animconv::farm
