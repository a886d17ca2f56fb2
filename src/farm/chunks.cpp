#include "farm/chunks.h"

#include <algorithm>
#include <stdexcept>

namespace animconv::farm {

std::vector<Chunk> cutIntoChunks(int64_t first, int64_t last, const Chunking& rule) {
  if (last < first || (rule.chunks > 0) == (rule.framesPerTask > 0))
    throw std::invalid_argument("cutIntoChunks: a non-empty range and one rule");
  const int64_t frames = last - first + 1;
  std::vector<Chunk> chunks;
  if (rule.framesPerTask > 0) {
    for (int64_t a = first; a <= last; a += rule.framesPerTask)
      chunks.push_back({static_cast<int>(chunks.size()), a, std::min(last, a + rule.framesPerTask - 1)});
    return chunks;
  }
  const int64_t n = std::min<int64_t>(rule.chunks, frames);
  const int64_t base = frames / n, longer = frames % n;
  int64_t a = first;
  for (int64_t i = 0; i < n; ++i) {
    const int64_t size = base + (i < longer ? 1 : 0);
    chunks.push_back({static_cast<int>(i), a, a + size - 1});
    a += size;
  }
  return chunks;
}

std::vector<Chunk> alignToSegments(const std::vector<Chunk>& chunks, const std::vector<int64_t>& segmentStarts) {
  if (chunks.size() < 2 || segmentStarts.empty()) return chunks;
  auto nearestStart = [&](int64_t f) {
    const auto above = std::lower_bound(segmentStarts.begin(), segmentStarts.end(), f);
    if (above == segmentStarts.end()) return segmentStarts.back();
    if (above == segmentStarts.begin()) return *above;
    const int64_t below = *(above - 1);
    return f - below <= *above - f ? below : *above;
  };
  std::vector<Chunk> aligned = chunks;
  for (size_t i = 1; i < aligned.size(); ++i) {
    const int64_t start = nearestStart(chunks[i].first);
    if (start <= aligned[i - 1].first) return chunks;  // two boundaries meet
    aligned[i].first = start;
    aligned[i - 1].last = start - 1;
  }
  return aligned;
}

}  // namespace animconv::farm
