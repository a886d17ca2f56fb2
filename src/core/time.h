#pragma once
// Time on the conversation's one clock, in seconds from the start of the first turn,
// and the frames of the scene's frame rate that sample it.
#include <cmath>
#include <cstdint>

namespace animconv {

using Seconds = double;

// Frame i shows the instant i / fps.
inline Seconds frameTime(int64_t frame, double fps) { return static_cast<double>(frame) / fps; }

// The frame whose instant is the last one at or before t.
inline int64_t frameAt(Seconds t, double fps) {
  return static_cast<int64_t>(std::floor(t * fps + 1e-9));
}

// Frames needed to cover a clip of the given duration (the last frame shows an instant < duration).
inline int64_t frameCount(Seconds duration, double fps) {
  return static_cast<int64_t>(std::ceil(duration * fps - 1e-9));
}

}  // namespace animconv
