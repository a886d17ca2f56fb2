#pragma once
// Another program run to its end, with its output captured and a time limit: how the farm
// talks to Slurm (sbatch, squeue, scancel, scontrol) and runs the stages before the render.
#include <chrono>
#include <string>
#include <vector>

namespace animconv::farm {

struct ProcessResult {
  int exitCode = -1;       // the program's exit status; 128 + N when signal N ended it
  bool notFound = false;   // the program is not on PATH (or cannot be run)
  bool timedOut = false;   // killed at the time limit
  std::string out, err;    // what it wrote to stdout and stderr

  bool ok() const { return !notFound && !timedOut && exitCode == 0; }
  // stderr, else stdout, trimmed: the program's own words for a failure.
  std::string message() const;
};

// Runs argv[0] (searched on PATH) with argv; stdin is /dev/null. Kills it (SIGKILL) when it
// has not ended within `limit`.
ProcessResult runProcess(const std::vector<std::string>& argv, std::chrono::milliseconds limit);

// The command line as a shell would read it back: each word quoted when it needs it.
std::string shellWords(const std::vector<std::string>& argv);
std::string shellQuote(const std::string& word);

}  // namespace animconv::farm
