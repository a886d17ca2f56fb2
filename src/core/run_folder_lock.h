#pragma once
// A lock on a run folder, so that two processes writing one folder cannot hurt each other.
//
// Every stage that writes a run folder holds its lock while it runs, in one of two modes:
// - exclusive: plan, say, speak, behave, animate, mux and run. Alone in the folder: a second
//   stage of any kind refuses to start while one runs.
// - shared: render, with or without --frames. Any number of renders run at once (a farm's
//   job array of `render --frames A:B` chunks into one folder), because a render writes only
//   frames, each under a temporary name renamed when complete, and a frame is the same bytes
//   whichever process draws it. No exclusive stage starts while a render runs, and no render
//   while an exclusive stage runs.
//
// The lock is flock(2) on `.animconv.lock` in the folder; the file stays there. The kernel
// drops the lock when its process ends, however it ends, so a killed run never leaves the
// folder locked. On NFS, Linux turns flock into a POSIX lock that every client sees.
#include <filesystem>
#include <string>

namespace animconv {

class RunFolderLock {
 public:
  enum class Mode { Shared, Exclusive };

  // Creates the folder if it is missing, then takes the lock without waiting. Throws
  // Error naming the folder when another process holds a lock that conflicts (and who, when
  // an exclusive holder wrote its name), or when the folder cannot be written (read-only,
  // no permission), before anything in it has changed. `holder` names this process in the
  // folder's lock file for others' messages: "animconv run".
  RunFolderLock(const std::filesystem::path& folder, Mode mode, const std::string& holder);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

  // The environment entry that hands this lock to a child process started with
  // inheritableFd() open: `animconv run` passes its lock to the `animconv mux` it starts,
  // whose own RunFolderLock then holds it through the inherited descriptor.
  static constexpr const char* kInheritedFdVariable = "ANIMCONV_RUN_FOLDER_LOCK_FD";
  // A descriptor for the lock without close-on-exec; the caller closes it after the spawn.
  int inheritableFd() const;

  static std::filesystem::path lockFile(const std::filesystem::path& folder);

 private:
  int fd_ = -1;
  bool inherited_ = false;  // held through a parent's descriptor: the parent releases it
  Mode mode_;
};

}  // namespace animconv
