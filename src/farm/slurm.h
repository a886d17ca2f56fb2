#pragma once
// The farm's side of Slurm: its client commands (sbatch, squeue, scancel, scontrol), run with
// a time limit so that a controller that does not answer gives one clear error instead of a
// hang. Every command reads the cluster from SLURM_CONF (or the site's slurm.conf), as a
// user's own commands do.
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace animconv::farm {

// What the queue says of one job or array task ("12_3"): its state (PENDING, RUNNING,
// COMPLETED, FAILED, CANCELLED, TIMEOUT, NODE_FAIL, ...) and the reason Slurm gives.
struct QueuedJob {
  std::string state;
  std::string reason;
  std::string command;  // the batch script: tells our job from another that reuses its id
};
using QueueView = std::map<std::string, QueuedJob>;

class Slurm {
 public:
  // How long a command may take before Slurm counts as not answering.
  static constexpr std::chrono::seconds kAnswerLimit{10};

  // Asks the controller whether a job with these sbatch options could run (sbatch
  // --test-only): throws Error when sbatch is missing, does not answer in time, or refuses
  // the options (an unknown partition, a bad site option), in Slurm's own words.
  void probe(const std::vector<std::string>& sbatchOptions) const;

  // Submits with `sbatch --parsable ARGS...` and returns the job id; throws Error with
  // sbatch's message.
  std::string submit(const std::vector<std::string>& args) const;

  // scancel; quiet about jobs that have already ended.
  void cancel(const std::vector<std::string>& jobIds) const;

  // Whether the cluster requeues a batch job that exits with `code` (slurm.conf RequeueExit).
  bool requeuesExit(int code) const;

  // The nodes of the partition (the default one when empty) that respond now (sinfo), 0 when
  // none does; nullopt when sinfo does not answer.
  std::optional<int> respondingNodes(const std::string& partition) const;

  // Every task of the given jobs that the controller still knows (squeue --array
  // --states=all); nullopt when squeue does not answer. Jobs finished longer ago than
  // MinJobAge are no longer listed.
  std::optional<QueueView> queue(const std::vector<std::string>& jobIds) const;
};

// "75", "1-9,18": whether `code` is in the list (slurm.conf's syntax for exit codes).
bool exitCodeListed(const std::string& list, int code);

}  // namespace animconv::farm
