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

}  // namespace animconv::farm
