#pragma once
// The batch scripts a farm run's jobs execute, written into the run folder so that a person
// can read (and rerun) exactly what each task did.
//
// farm/render.sbatch: array task i runs chunk i's `animconv render ... --frames A:B` with as
// many threads as Slurm gave it. A failed attempt is retried at most FarmRun::retries times,
// by exiting 75 for Slurm to requeue the task (RequeueExit=75) or, where the cluster does not
// requeue that code, again inside the same allocation; each attempt resumes from the frames
// on disk (render skips a frame whose key matches). Bad input (exit 2) is never retried.
//
// farm/plates.sbatch: plates array task i runs `animconv render ... --plates-only
// --plate-share i/N`, retried as a render task is; the render tasks start once every plates
// task has succeeded.
//
// farm/mux.sbatch: `animconv mux --verify-frames` with the render's size and samples, which
// refuses a frame set with a missing or stale frame before writing anything.
#include <string>

#include "farm/farm_run.h"

namespace animconv::farm {

// The exit code with which a task asks Slurm to requeue it (slurm.conf RequeueExit).
inline constexpr int kRequeueExit = 75;

std::string renderScript(const FarmRun& run);
std::string platesScript(const FarmRun& run);
std::string muxScript(const FarmRun& run);

}  // namespace animconv::farm
