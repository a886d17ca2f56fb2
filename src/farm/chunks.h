#pragma once
// A clip's frames cut into the chunks that the render tasks of one job array draw: contiguous
// ranges in frame order, task i drawing chunk i. `--chunks N` cuts the clip into N chunks
// whose sizes differ by one frame at most (the longer ones first); `--frames-per-task K`
// into chunks of K frames, the last one shorter. A chunk is never empty. The boundaries need
// not fall where video segments start: a segment two chunks share is encoded by the task
// that draws its part last (video/mux.h).
#include <cstdint>
#include <vector>

namespace animconv::farm {

struct Chunk {
  int task = 0;                // the array task that draws it
  int64_t first = 0, last = 0; // inclusive

  int64_t frames() const { return last - first + 1; }
};

struct Chunking {
  int chunks = 0;              // > 0: this many chunks (fewer when the clip is shorter)
  int64_t framesPerTask = 0;   // > 0: this many frames per chunk
};

// The frames first..last (inclusive, first <= last) cut by `rule`; exactly one of its fields
// must be positive.
std::vector<Chunk> cutIntoChunks(int64_t first, int64_t last, const Chunking& rule);

}  // namespace animconv::farm
