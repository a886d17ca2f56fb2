#include "farm/job_scripts.h"

#include <fmt/core.h>

#include "farm/process.h"
#include "farm/task_state.h"

namespace animconv::farm {

namespace {

// The CPUs Slurm gave this job on its node: --cpus-per-task when set, else the node's share
// ("2", or "2(x3)" for several nodes).
constexpr const char* kThreadsFromAllocation =
    "threads=\"${SLURM_CPUS_PER_TASK:-${SLURM_JOB_CPUS_PER_NODE:-0}}\"\n"
    "threads=\"${threads%%[!0-9]*}\"\n";

}  // namespace

std::string renderScript(const FarmRun& run) {
  std::string chunks;
  for (const ChunkJob& c : run.chunks)
    chunks += fmt::format("  {}) cmd=({}) ;;\n", c.chunk.task, shellWords(c.command));
  return fmt::format(R"sh(#!/bin/bash
# The render tasks of scene '{scene}' (docs/farm.md), written by `animconv farm submit`.
# Array task i draws chunk i. A failed attempt is retried at most {retries} times ({how});
# every attempt resumes from the frames already on disk. Bad input (exit 2) is not retried.
set -u
task="${{SLURM_ARRAY_TASK_ID:?not a Slurm array task}}"
case "$task" in
{chunks}  *) echo "animconv farm: no chunk $task" >&2; exit 2 ;;
esac
retries={retries}
retry_by={retryBy}
{threads}state_file={stateDir}/"$task".json
attempt=$((${{SLURM_RESTART_COUNT:-0}} + 1))
started="$(date +%s.%N)"
{note}
trap 'note failed 143 "$(date +%s.%N)"; exit 143' TERM
while :; do
  echo "animconv farm: task $task, attempt $attempt of $((retries + 1)), on $(hostname -s) at $(date -u +%FT%TZ), $threads threads"
  note running null null
  "${{cmd[@]}}" --threads "$threads" --report {stateDir}/"$task".render.json
  code=$?
  ended="$(date +%s.%N)"
  if ((code == 0)); then
    echo "animconv farm: task $task done"
    note done 0 "$ended"
    exit 0
  fi
  if ((code == 2 || attempt > retries)); then
    echo "animconv farm: task $task failed with exit $code on attempt $attempt; not retried"
    note failed "$code" "$ended"
    exit "$code"
  fi
  echo "animconv farm: task $task failed with exit $code on attempt $attempt; retrying"
  if [[ "$retry_by" == requeue ]]; then
    note retrying "$code" "$ended"
    exit {requeueExit}
  fi
  attempt=$((attempt + 1))
  started="$(date +%s.%N)"
done
)sh",
                     fmt::arg("scene", run.sceneName), fmt::arg("retries", run.retries),
                     fmt::arg("how", run.retryBy == "requeue" ? fmt::format("it exits {0} and Slurm requeues it, RequeueExit={0}", kRequeueExit)
                                                              : std::string("again in the same allocation")),
                     fmt::arg("requeueExit", kRequeueExit),
                     fmt::arg("chunks", chunks), fmt::arg("retryBy", run.retryBy),
                     fmt::arg("threads", kThreadsFromAllocation), fmt::arg("stateDir", shellQuote(run.tasksDir().string())),
                     fmt::arg("note", noteFunctionScript()));
}

std::string muxScript(const FarmRun& run) {
  return fmt::format(R"sh(#!/bin/bash
# The mux of scene '{scene}' (docs/farm.md), written by `animconv farm submit`: it runs once
# every render task of job {job} has succeeded, and refuses a missing or stale frame.
set -u
{threads}state_file={state}
attempt=$((${{SLURM_RESTART_COUNT:-0}} + 1))
started="$(date +%s.%N)"
{note}
trap 'note failed 143 "$(date +%s.%N)"; exit 143' TERM
echo "animconv farm: mux on $(hostname -s) at $(date -u +%FT%TZ), $threads threads"
note running null null
{command} --threads "$threads"
code=$?
if ((code == 0)); then note done 0 "$(date +%s.%N)"; else note failed "$code" "$(date +%s.%N)"; fi
exit "$code"
)sh",
                     fmt::arg("scene", run.sceneName), fmt::arg("job", run.renderJob),
                     fmt::arg("threads", kThreadsFromAllocation), fmt::arg("state", shellQuote(run.muxState().string())),
                     fmt::arg("note", noteFunctionScript()), fmt::arg("command", shellWords(run.muxCommand)));
}

}  // namespace animconv::farm
