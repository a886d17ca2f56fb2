#include "farm/run_status.h"

#include <dirent.h>

#include <cerrno>

#include <set>

#include <fmt/core.h>

#include "core/error.h"
#include "render/animation_clip.h"
#include "render/render_animation.h"
#include "scene/scene.h"

namespace animconv::farm {

namespace fs = std::filesystem;

namespace {

std::optional<QueuedJob> queued(const FarmRun& run, const std::optional<QueueView>& queue, const std::string& id) {
  if (!queue) return std::nullopt;
  const auto it = queue->find(id);
  if (it == queue->end() || !isOurs(run, it->second)) return std::nullopt;
  return it->second;
}

std::string attemptText(const FarmRun& run, const TaskState& s) {
  return fmt::format("attempt {} of {} on {}", s.attempt, run.retries + 1, s.host);
}

std::string relativeToCwd(const fs::path& p) {
  std::error_code ec;
  const fs::path rel = fs::relative(p, fs::current_path(), ec);
  return ec || rel.empty() || rel.string().rfind("..", 0) == 0 ? p.string() : rel.string();
}

// A job that its script retries (a render task, a plates task), from its state file and the queue.
JobStatus retriedJobStatus(const FarmRun& run, const fs::path& stateFile, const std::string& jobId,
                           const std::optional<QueueView>& queue) {
  JobStatus t{Phase::Pending, {}, readTaskState(stateFile)};
  const std::optional<TaskState>& s = t.state;
  const std::optional<QueuedJob> q = queued(run, queue, jobId);
  if (s && s->state == "done") {
    t.phase = Phase::Done;
    t.detail = fmt::format("{}, {:.1f} s", attemptText(run, *s), s->ended - s->started);
  } else if (q && !hasEnded(q->state)) {
    if (q->state == "PENDING") {
      t.phase = Phase::Pending;
      t.detail = s && s->state == "retrying"
                     ? fmt::format("attempt {} of {} waits ({}) after exit {}", s->attempt + 1, run.retries + 1,
                                   q->reason, s->exitCode)
                     : fmt::format("waits ({})", q->reason);
    } else {
      t.phase = Phase::Running;
      t.detail = s ? attemptText(run, *s) : q->state;
    }
  } else if (q && q->state == "COMPLETED") {
    t.phase = Phase::Done;
  } else if (q && s && s->state == "retrying") {
    // It exited 75 for Slurm to requeue it (RequeueExit, checked at submit): the queue may
    // show it ended for a moment before it is pending again.
    t.phase = Phase::Pending;
    t.detail = fmt::format("attempt {} of {} is being requeued after exit {}", s->attempt + 1, run.retries + 1,
                           s->exitCode);
  } else if (q) {
    t.phase = Phase::Failed;
    t.detail = s ? fmt::format("exit {} on {} (Slurm: {})", s->exitCode, attemptText(run, *s), q->state)
                 : "Slurm: " + q->state;
  } else if (s && s->state == "failed") {
    t.phase = Phase::Failed;
    t.detail = fmt::format("exit {} on {}", s->exitCode, attemptText(run, *s));
  } else if (!queue) {
    t.phase = s ? Phase::Running : Phase::Pending;
    t.detail = s ? attemptText(run, *s) + " (Slurm does not answer: from its state file)" : "Slurm does not answer";
  } else {
    t.phase = Phase::Failed;
    t.detail = s ? fmt::format("no longer in Slurm's queue and {} did not finish (cancelled, or its node failed)",
                               attemptText(run, *s))
                 : "no longer in Slurm's queue and never started (cancelled?)";
  }
  return t;
}

TaskStatus taskStatus(const FarmRun& run, const ChunkJob& chunk, const std::optional<QueueView>& queue) {
  JobStatus j = retriedJobStatus(run, run.taskState(chunk.chunk.task), run.taskJobId(chunk.chunk.task), queue);
  return {chunk, j.phase, std::move(j.detail), std::move(j.state)};
}

JobStatus muxStatus(const FarmRun& run, const std::optional<QueueView>& queue) {
  JobStatus m{Phase::Pending, {}, readTaskState(run.muxState())};
  const std::optional<TaskState>& s = m.state;
  const std::optional<QueuedJob> q = queued(run, queue, run.muxJob);
  if (s && s->state == "done") {
    m.phase = Phase::Done;
    m.detail = fmt::format("done on {}, {:.1f} s", s->host, s->ended - s->started);
  } else if (q && !hasEnded(q->state)) {
    m.phase = q->state == "PENDING" ? Phase::Pending : Phase::Running;
    m.detail = q->state != "PENDING"      ? "running" + (s ? " on " + s->host : std::string())
               : q->reason == "Dependency" ? "waits for the render tasks"
                                           : "waits (" + q->reason + ")";
  } else if (q && q->state == "COMPLETED") {
    m.phase = Phase::Done;
    m.detail = "done";
  } else if (q && q->reason == "DependencyNeverSatisfied") {
    m.phase = Phase::Failed;
    m.detail = "cancelled by Slurm: a render task failed";
  } else if (q) {
    m.phase = Phase::Failed;
    m.detail = q->state + (s ? fmt::format(" (exit {})", s->exitCode) : std::string());
  } else if (s && s->state == "failed") {
    m.phase = Phase::Failed;
    m.detail = fmt::format("failed with exit {} on {}", s->exitCode, s->host);
  } else if (!queue) {
    m.phase = s ? Phase::Running : Phase::Pending;
    m.detail = "Slurm does not answer";
  } else {
    m.phase = Phase::Failed;
    m.detail = s ? "no longer in Slurm's queue and did not finish" : "no longer in Slurm's queue (cancelled?)";
  }
  return m;
}

}  // namespace

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::Pending: return "pending";
    case Phase::Running: return "running";
    case Phase::Done: return "done";
    case Phase::Failed: return "failed";
  }
  return "?";
}

int64_t RunStatus::count(Phase p) const {
  int64_t n = 0;
  for (const auto& t : tasks) n += t.phase == p;
  return n;
}

Phase RunStatus::platesPhase() const {
  int done = 0, running = 0;
  for (const JobStatus& p : plates) {
    if (p.phase == Phase::Failed) return Phase::Failed;
    done += p.phase == Phase::Done, running += p.phase == Phase::Running;
  }
  return done == static_cast<int>(plates.size()) ? Phase::Done : running ? Phase::Running : Phase::Pending;
}

FrameCounter::FrameCounter(const FarmRun& run) : run_(run) {}

int64_t FrameCounter::count() {
  if (!key_) {
    // Until the scene and animation.glb can be read, no frame can be told to be this run's;
    // the tasks report what is wrong with them.
    try {
      const scene::Scene scene = scene::loadScene(run_.scene);
      const render::AnimationClip clip = render::AnimationClip::load(run_.runDir / "animation.glb");
      key_.emplace(clip.hash, scene, run_.width, run_.height, run_.spp, direction::readShots(run_.runDir / "shots.json", &scene));
    } catch (const Error&) {
      return 0;
    }
  }
  const fs::path framesDir = run_.runDir / "frames";
  std::map<int64_t, uint64_t> listed;  // frame -> inode, for this run's frames on disk
  if (DIR* dir = ::opendir(framesDir.c_str())) {
    bool listedAll = true;
    for (;;) {
      errno = 0;
      const dirent* e = ::readdir(dir);
      if (!e) {
        listedAll = errno == 0;
        break;
      }
      const std::string_view name = e->d_name;
      int64_t f = 0;
      size_t digits = 0;
      while (digits < name.size() && digits < 12 && name[digits] >= '0' && name[digits] <= '9')
        f = f * 10 + (name[digits++] - '0');
      // Exactly the name the renderer gives frame f (not a temporary, not "0042.png").
      if (digits == 0 || f < run_.first || f > run_.last || name != render::framePath({}, f).filename().string())
        continue;
      listed.emplace(f, static_cast<uint64_t>(e->d_ino));
    }
    ::closedir(dir);
    // A listing cut short says nothing of the frames it did not reach: the last count stands.
    if (!listedAll) return last_;
  }
  std::erase_if(seen_, [&](const auto& s) { return !listed.count(s.first); });
  int64_t current = 0;
  for (const auto& [f, inode] : listed) {
    auto it = seen_.find(f);
    // A frame that was this run's is trusted while its inode stays; one that was not is read
    // again at each count, so a good frame renamed over it counts even where a filesystem
    // gives every file the same inode number.
    if (it == seen_.end() || it->second.inode != inode || !it->second.current)
      it = seen_.insert_or_assign(f, Seen{inode, render::readFrameKey(render::framePath(framesDir, f)) == key_->at(f)})
               .first;
    current += it->second.current;
  }
  return last_ = current;
}

bool hasEnded(const std::string& state) {
  static const std::set<std::string> active = {"PENDING",  "RUNNING",       "COMPLETING",    "CONFIGURING",
                                               "SUSPENDED", "REQUEUED",     "REQUEUE_HOLD",  "REQUEUE_FED",
                                               "RESIZING",  "SIGNALING",    "STAGE_OUT",     "STOPPED",
                                               "RESV_DEL_HOLD", "POWER_UP_NODE", "UPDATE_DB"};
  return !active.count(state);
}

bool isOurs(const FarmRun& run, const QueuedJob& job) {
  return job.command == run.renderScript().string() || job.command == run.muxScript().string() ||
         job.command == run.platesScript().string();
}

RunStatus runStatus(const FarmRun& run, const std::optional<QueueView>& queue, FrameCounter& frames) {
  RunStatus s;
  s.run = &run;
  s.slurmAnswered = queue.has_value();
  s.framesOnDisk = frames.count();
  for (int t = 0; t < run.platesTasks(); ++t)
    s.plates.push_back(retriedJobStatus(run, run.platesState(t), run.platesTaskJobId(t), queue));
  const bool platesFailed = s.platesPhase() == Phase::Failed;
  for (const ChunkJob& c : run.chunks) {
    s.tasks.push_back(taskStatus(run, c, queue));
    // Slurm cancels the tasks once a plates task they wait for has failed (or will, at a
    // later scheduling pass): say why, rather than "cancelled".
    TaskStatus& t = s.tasks.back();
    if (platesFailed && !t.state && t.phase != Phase::Done) {
      t.phase = Phase::Failed;
      t.detail = "not run: a plates task failed";
    }
  }
  s.mux = muxStatus(run, queue);
  // A mux still waiting on its dependency after a render task failed for good can never run;
  // Slurm marks it DependencyNeverSatisfied only at a later scheduling pass.
  if (s.mux.phase == Phase::Pending && s.count(Phase::Failed)) {
    s.mux.phase = Phase::Failed;
    s.mux.detail = "cannot run: a render task failed";
  }
  std::error_code ec;
  s.mp4 = s.mux.phase == Phase::Done && fs::is_regular_file(run.mp4(), ec);
  for (size_t t = 0; t < s.plates.size() && s.failure.empty(); ++t)
    if (s.plates[t].phase == Phase::Failed)
      s.failure = fmt::format("{}: plates task {} failed: {}; log: {}", run.sceneName, t, s.plates[t].detail,
                              relativeToCwd(run.platesLog(static_cast<int>(t))));
  for (const TaskStatus& t : s.tasks)
    if (t.phase == Phase::Failed && s.failure.empty())
      s.failure = fmt::format("{}: task {} (frames {}:{}) failed: {}; log: {}", run.sceneName, t.chunk.chunk.task,
                              t.chunk.chunk.first, t.chunk.chunk.last, t.detail,
                              relativeToCwd(run.taskLog(t.chunk.chunk.task)));
  if (s.failure.empty() && s.mux.phase == Phase::Failed)
    s.failure = fmt::format("{}: the mux failed: {}; log: {}", run.sceneName, s.mux.detail, relativeToCwd(run.muxLog()));
  if (!s.failure.empty()) s.outcome = Phase::Failed;
  else if (s.mp4) s.outcome = Phase::Done;
  else if (s.mux.phase == Phase::Done) {
    s.outcome = Phase::Failed;
    s.failure = fmt::format("{}: the mux ended but {} is not there", run.sceneName, relativeToCwd(run.mp4()));
  } else if (s.count(Phase::Running) || s.mux.phase == Phase::Running) s.outcome = Phase::Running;
  return s;
}

std::string describe(const RunStatus& s, bool everyTask) {
  const FarmRun& run = *s.run;
  std::string plates;
  if (!s.plates.empty()) {
    int done = 0;
    for (const JobStatus& p : s.plates) done += p.phase == Phase::Done;
    plates = fmt::format("plates: {} ({} of {} task{} done); ", phaseName(s.platesPhase()), done, s.plates.size(),
                         s.plates.size() == 1 ? "" : "s");
  }
  std::string text = fmt::format(
      "{} ({}): {}; frames {}/{} on disk; {}tasks: {} pending, {} running, {} done, {} failed; mux: {}{}\n",
      relativeToCwd(run.runDir), run.sceneName, phaseName(s.outcome), s.framesOnDisk, run.frames(), plates,
      s.count(Phase::Pending), s.count(Phase::Running), s.count(Phase::Done), s.count(Phase::Failed),
      phaseName(s.mux.phase), s.mux.detail.empty() ? "" : " (" + s.mux.detail + ")");
  for (size_t t = 0; t < s.plates.size(); ++t)
    if (everyTask || s.plates[t].phase != Phase::Done)
      text += fmt::format("  plates task {}: {}{}\n", t, phaseName(s.plates[t].phase),
                          s.plates[t].detail.empty() ? "" : ", " + s.plates[t].detail);
  for (const TaskStatus& t : s.tasks)
    if (everyTask || t.phase != Phase::Done)
      text += fmt::format("  task {} (frames {}:{}): {}{}\n", t.chunk.chunk.task, t.chunk.chunk.first,
                          t.chunk.chunk.last, phaseName(t.phase), t.detail.empty() ? "" : ", " + t.detail);
  if (!s.slurmAnswered) text += "  (Slurm does not answer: what the run folder says)\n";
  if (s.mp4) text += "  MP4: " + relativeToCwd(run.mp4()) + "\n";
  if (!s.failure.empty()) text += "  " + s.failure + "\n";
  return text;
}

}  // namespace animconv::farm
