#pragma once
// A stage run as a fresh `animconv <stage>` process. `run` encodes the MP4 this way: libx264
// reads some memory it never wrote, so its bytes depended on what the earlier stages had left
// in the heap (identical pictures, different MP4s from run to run). A fresh process starts
// from zeroed pages, as a standalone `animconv mux` does, and gives the same bytes every time.
// The child is started before the render, with a pipe on its stdin, so it encodes each frame
// as the render hands it over (video/frame_stream.h).
#include <sys/types.h>

#include <string>
#include <vector>

namespace animconv::cli {

class ChildStage {
 public:
  // Starts this executable with `args` (after argv[0]); stdout and stderr are shared, stdin
  // is the read end of a pipe whose write end is `input()`. `lockFd`, when given, is the
  // run folder's lock (RunFolderLock::inheritableFd()): the child inherits it, named in its
  // environment, and this process closes its copy once the child has started.
  explicit ChildStage(const std::vector<std::string>& args, int lockFd = -1);
  ~ChildStage();  // stops a child that was never finished
  ChildStage(const ChildStage&) = delete;
  ChildStage& operator=(const ChildStage&) = delete;

  int input() const { return input_; }

  // Closes the pipe and waits: the child's exit status (a child killed by a signal fails).
  int finish();

 private:
  pid_t pid_ = -1;
  int input_ = -1;
};

}  // namespace animconv::cli
