#pragma once
// A stage run as a fresh `animconv <stage>` process. `run` encodes the MP4 this way: libx264
// reads some memory it never wrote, so its bytes depended on what the earlier stages had left
// in the heap (identical pictures, different MP4s from run to run). A fresh process starts
// from zeroed pages, as a standalone `animconv mux` does, and gives the same bytes every time.
#include <string>
#include <vector>

namespace animconv::cli {

// Runs this executable with `args` (after argv[0]), stdin/stdout/stderr shared, and returns
// its exit status; a child killed by a signal counts as a failure.
int runSelf(const std::vector<std::string>& args);

}  // namespace animconv::cli
