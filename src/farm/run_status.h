#pragma once
// Where a farm run stands, from what is on disk first (the frames, the jobs' state files,
// the MP4) and from Slurm's queue for what is still waiting or running: a run can be followed
// after Slurm has forgotten its jobs, and even when the controller does not answer.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "farm/farm_run.h"
#include "farm/slurm.h"
#include "farm/task_state.h"
#include "render/frame_key.h"

namespace animconv::farm {

enum class Phase { Pending, Running, Done, Failed };
const char* phaseName(Phase p);

// One job's standing: a plates task, the mux.
struct JobStatus {
  Phase phase = Phase::Pending;
  std::string detail;   // "attempt 2 of 3 on node07", "exit 1 on attempt 3", ...
  std::optional<TaskState> state;
};

struct TaskStatus {
  ChunkJob chunk;
  Phase phase = Phase::Pending;
  std::string detail;
  std::optional<TaskState> state;
};

struct RunStatus {
  const FarmRun* run = nullptr;
  int64_t framesOnDisk = 0;   // frames of the clip on disk that are this run's (their frame key)
  std::vector<JobStatus> plates;  // each plates task's, when the run has a plates array
  Phase platesPhase() const;     // Failed if one failed, else Done when all are, ...
  std::vector<TaskStatus> tasks;
  JobStatus mux;
  bool slurmAnswered = true;
  bool mp4 = false;           // the MP4 of this run is there
  Phase outcome = Phase::Pending;  // Done: the MP4 is made; Failed: it will not be
  std::string failure;        // the first failed job, with its log

  int64_t count(Phase p) const;
};

// Counts a run's frames on disk that carry its frame key, reading each frame's key only when
// the file is new since it was last read: one listing of the frames folder a count, no stat
// of each frame (a waiter that stat'ed all 982 frames of a clip twice a second took a
// twentieth of a core from the tasks beside it). The renderer puts every frame in place by a
// rename, so a new file is a new inode; a frame found not to be this run's is read again at
// each count.
class FrameCounter {
 public:
  explicit FrameCounter(const FarmRun& run);
  int64_t count();

 private:
  const FarmRun& run_;
  std::optional<render::FrameKeys> key_;  // once animation.glb and shots.json are readable
  struct Seen {
    uint64_t inode = 0;
    bool current = false;
  };
  std::map<int64_t, Seen> seen_;
  int64_t last_ = 0;  // the last count made
};

// Whether a Slurm job state is final (COMPLETED, FAILED, CANCELLED, TIMEOUT, ...).
bool hasEnded(const std::string& state);
// Whether a queued job is this run's: its batch script is the run's (a restarted cluster
// gives old job ids to new jobs).
bool isOurs(const FarmRun& run, const QueuedJob& job);

// The run's status; `queue` is nullopt when Slurm did not answer.
RunStatus runStatus(const FarmRun& run, const std::optional<QueueView>& queue, FrameCounter& frames);

// Several lines for a person: the counts, then every task that is not done, and the MP4.
std::string describe(const RunStatus& status, bool everyTask = false);

}  // namespace animconv::farm
