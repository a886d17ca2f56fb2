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

// What a retried job (a render task, a plates task) runs once its script has set cmd,
// $what (how its log names it), $state_file and $report_file: the command with the job's
// threads and --report, retried as FarmRun::retries and retryBy say, and its state noted
// at each step (farm/task_state.h).
std::string retryLoop(const FarmRun& run) {
  return fmt::format(R"sh(retries={retries}
retry_by={retryBy}
{threads}attempt=$((${{SLURM_RESTART_COUNT:-0}} + 1))
started="$(date +%s.%N)"
{note}
trap 'note failed 143 "$(date +%s.%N)"; exit 143' TERM
while :; do
  echo "animconv farm: $what, attempt $attempt of $((retries + 1)), on $(hostname -s) at $(date -u +%FT%TZ), $threads threads"
  note running null null
  "${{cmd[@]}}" --threads "$threads" --report "$report_file"
  code=$?
  ended="$(date +%s.%N)"
  if ((code == 0)); then
    echo "animconv farm: $what done"
    note done 0 "$ended"
    exit 0
  fi
  if ((code == 2 || attempt > retries)); then
    echo "animconv farm: $what failed with exit $code on attempt $attempt; not retried"
    note failed "$code" "$ended"
    exit "$code"
  fi
  echo "animconv farm: $what failed with exit $code on attempt $attempt; retrying"
  if [[ "$retry_by" == requeue ]]; then
    note retrying "$code" "$ended"
    exit {requeueExit}
  fi
  attempt=$((attempt + 1))
  started="$(date +%s.%N)"
done
)sh",
                     fmt::arg("retries", run.retries), fmt::arg("retryBy", run.retryBy),
                     fmt::arg("requeueExit", kRequeueExit), fmt::arg("threads", kThreadsFromAllocation),
                     fmt::arg("note", noteFunctionScript()));
}

std::string retryPolicy(const FarmRun& run) {
  return run.retryBy == "requeue" ? fmt::format("it exits {0} and Slurm requeues it, RequeueExit={0}", kRequeueExit)
                                  : std::string("again in the same allocation");
}

// The case statement that sets cmd to array task $task's command.
std::string commandOfTask(const std::vector<std::vector<std::string>>& commands, const std::string& what) {
  std::string cases;
  for (size_t i = 0; i < commands.size(); ++i) cases += fmt::format("  {}) cmd=({}) ;;\n", i, shellWords(commands[i]));
  return fmt::format("case \"$task\" in\n{}  *) echo \"animconv farm: no {} $task\" >&2; exit 2 ;;\nesac\n", cases, what);
}

}  // namespace

std::string renderScript(const FarmRun& run) {
  std::vector<std::vector<std::string>> commands;
  for (const ChunkJob& c : run.chunks) commands.push_back(c.command);
  return fmt::format(R"sh(#!/bin/bash
# The render tasks of scene '{scene}' (docs/farm.md), written by `animconv farm submit`.
# Array task i draws chunk i. A failed attempt is retried at most {retries} times ({how});
# every attempt resumes from the frames already on disk. Bad input (exit 2) is not retried.
set -u
task="${{SLURM_ARRAY_TASK_ID:?not a Slurm array task}}"
{cases}what="task $task"
state_file={stateDir}/"$task".json
report_file={stateDir}/"$task".render.json
{loop})sh",
                     fmt::arg("scene", run.sceneName), fmt::arg("retries", run.retries), fmt::arg("how", retryPolicy(run)),
                     fmt::arg("cases", commandOfTask(commands, "chunk")),
                     fmt::arg("stateDir", shellQuote(run.tasksDir().string())), fmt::arg("loop", retryLoop(run)));
}

std::string platesScript(const FarmRun& run) {
  return fmt::format(R"sh(#!/bin/bash
# The plates tasks of scene '{scene}' (docs/farm.md), written by `animconv farm submit`:
# array task i traces share i of the still plates into plates/ before the render tasks
# start, which then read them. A failed attempt is retried at most {retries} times ({how});
# an attempt keeps the plates already written. Bad input (exit 2) is not retried.
set -u
task="${{SLURM_ARRAY_TASK_ID:?not a Slurm array task}}"
{cases}what="plates task $task"
state_file={stateDir}/"$task".json
report_file={stateDir}/"$task".render.json
{loop})sh",
                     fmt::arg("scene", run.sceneName), fmt::arg("retries", run.retries), fmt::arg("how", retryPolicy(run)),
                     fmt::arg("cases", commandOfTask(run.platesCommands, "plates share")),
                     fmt::arg("stateDir", shellQuote(run.platesDir().string())), fmt::arg("loop", retryLoop(run)));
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
