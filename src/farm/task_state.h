#pragma once
// What a farm job last did, as its batch script records it in the run folder
// (farm/tasks/<task>.json for a render task, farm/mux.json for the mux), so that
// `farm status` knows a task's result after Slurm has forgotten the job (MinJobAge, and no
// accounting on many clusters). The script writes it to a temporary name and renames it.
//   {"state": "done", "attempt": 1, "exitCode": 0, "host": "node07", "job": "12",
//    "started": 1765900000.12, "ended": 1765900061.50}
// state: running, retrying (exited 75 for Slurm to requeue it), done, failed.
#include <filesystem>
#include <optional>
#include <string>

namespace animconv::farm {

struct TaskState {
  std::string state;
  int attempt = 0;
  int exitCode = 0;
  std::string host, job;
  double started = 0, ended = 0;  // seconds since 1970; ended is 0 while it runs
};

// Nullopt when the job has not written its state yet (or it is unreadable).
std::optional<TaskState> readTaskState(const std::filesystem::path& path);

// The shell function the batch scripts call to write their state: `note STATE EXIT ENDED`,
// with $attempt, $started and $state_file set by the script.
std::string noteFunctionScript();

}  // namespace animconv::farm
