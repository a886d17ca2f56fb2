#pragma once
// Which frames a clip holds and the stretch of the speech clock they show. Frame i shows
// the instant i / fps (core/time.h); a clip of frames first..last covers
// [first / fps, (last + 1) / fps), and its sound is that same stretch of speech.wav.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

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

// The video of a clip is encoded in segments: from the clip's first frame, runs of
// `segmentFrames` frames (the last one shorter, or up to half a segment longer), each by a fresh encoder, so that each starts
// at a key frame and needs nothing of the others. A farm task encodes the segments of its own
// chunk (and a segment it shares with the chunk beside, when it draws its part last) and the
// mux only joins them (docs/farm.md), and `animconv run` encodes the very same segments: the
// segmentation depends on the clip alone, never on how it was cut into chunks. One second of
// frames: a seek lands at most a second before its target, and a key frame a second costs
// little of the stream.
int64_t segmentFramesFor(double fps);

// The clip's segments in order; every one a ClipRange of the same fps.
std::vector<ClipRange> clipSegments(const ClipRange& clip, int64_t segmentFrames);

}  // namespace animconv::video
