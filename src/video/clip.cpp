#include "video/clip.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/time.h"

namespace animconv::video {

ClipRange clipRange(double duration, double fps,
                    const std::optional<std::pair<int64_t, int64_t>>& frames) {
  if (!(fps > 0)) throw InputError(fmt::format("frame rate must be positive, found {}", fps));
  const int64_t total = frameCount(duration, fps);
  if (total <= 0) throw InputError("the speech timeline is empty: nothing to mux");
  ClipRange clip{0, total - 1, fps};
  if (frames) {
    if (frames->first >= total)
      throw InputError(fmt::format("--frames {}:{}: the conversation has frames 0:{} only",
                                   frames->first, frames->second, total - 1));
    clip.first = frames->first;
    clip.last = std::min(frames->second, total - 1);
  }
  return clip;
}

int64_t segmentFramesFor(double fps) { return std::max<int64_t>(1, std::llround(fps)); }

std::vector<ClipRange> clipSegments(const ClipRange& clip, int64_t segmentFrames) {
  std::vector<ClipRange> segments;
  for (int64_t a = clip.first; a <= clip.last; a += segmentFrames) {
    int64_t last = std::min(clip.last, a + segmentFrames - 1);
    // A remainder shorter than half a segment joins the one before it: a few frames' segment
    // would cost a key frame for little.
    if (clip.last - last < segmentFrames / 2) last = clip.last;
    segments.push_back({a, last, clip.fps});
    if (last == clip.last) break;
  }
  return segments;
}

}  // namespace animconv::video
