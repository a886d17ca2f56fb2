#pragma once
// A clip's frames cut into the chunks that the render tasks of one job array draw: contiguous
// ranges in frame order, task i drawing chunk i. `--chunks N` cuts the clip into N chunks
// whose sizes differ by one frame at most (the longer ones first); `--frames-per-task K`
// into chunks of K frames, the last one shorter. A chunk is never empty.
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

// The chunks with every boundary moved to the nearest start of a video segment
// (`segmentStarts`, ascending, the first one the first chunk's first frame; video/clip.h), so
// that each task encodes whole segments and the mux only joins them. When two boundaries
// would meet (more chunks than segments allow), the chunks are kept as they were: the mux
// then encodes the segments that no single chunk holds.
std::vector<Chunk> alignToSegments(const std::vector<Chunk>& chunks, const std::vector<int64_t>& segmentStarts);

}  // namespace animconv::farm
