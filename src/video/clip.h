#pragma once
// Which frames a clip holds and the stretch of the speech clock they show. Frame i shows
// the instant i / fps (core/time.h); a clip of frames first..last covers
// [first / fps, (last + 1) / fps), and its sound is that same stretch of speech.wav.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <utility>

namespace animconv::video {

struct ClipRange {
  int64_t first = 0, last = -1;  // inclusive
  double fps = 30;

  int64_t frames() const { return last - first + 1; }
  double start() const { return static_cast<double>(first) / fps; }
  double end() const { return static_cast<double>(last + 1) / fps; }
  double duration() const { return end() - start(); }
};

// The whole conversation (every frame the renderer writes for `duration` seconds), or the
// frames asked for with --frames A:B, clamped to the conversation. Throws InputError when
// the range lies outside it.
ClipRange clipRange(double duration, double fps,
                    const std::optional<std::pair<int64_t, int64_t>>& frames);

}  // namespace animconv::video
