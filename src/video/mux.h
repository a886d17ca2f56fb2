#pragma once
// The mux stage's work: the clip's frames (frames/NNNNN.png) and the same stretch of
// speech.wav into one MP4, written under a temporary name and renamed when complete. The
// video is encoded segment by segment (video/clip.h); a segment that a farm task encoded
// already (segments/NNNNN.seg with this clip's key) is joined as it is, the others are
// encoded here. A farm task's mux encodes only the segments of its chunk, and those it
// shares with the chunks beside when it finds all their frames, into segments/.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "video/clip.h"

namespace animconv::video {

struct MuxRequest {
  std::filesystem::path framesDir;   // frames/NNNNN.png
  std::filesystem::path wav;         // speech.wav
  std::filesystem::path output;      // bank.mp4
  ClipRange clip;
  int crf = 20;
  std::string preset = "medium";     // libx264's speed/size trade-off
  int streamFd = -1;                 // >= 0: frames arrive here from run (video/frame_stream.h)
  bool quiet = false;                // no progress bar
  // Segments: segmentsDir's files are used when they carry the key made from framesKey (what
  // the frames show, render/frame_key.h) and the encoder's settings; with framesKey empty
  // they are neither read nor written.
  std::filesystem::path segmentsDir{};
  std::string framesKey{};
  int64_t segmentFrames = 0;         // 0: segmentFramesFor(clip.fps)
  // Encode only the clip's segments that lie within these frames into segmentsDir (those
  // there already with the key are kept), and write no MP4: a farm task's share. A segment
  // these frames hold only part of is shared with the chunks beside them: it is encoded, from
  // frames/, by whichever of them finds every frame of it there once its own part is
  // (docs/farm.md).
  std::optional<std::pair<int64_t, int64_t>> segmentsWithin{};
  // Whether frames/NNNNN.png holds the clip's frame f as it is drawn now (its key,
  // render/frame_key.h); a shared segment is only encoded when every frame of it does.
  // Unset: a frame that exists will do.
  std::function<bool(int64_t frame)> frameIsCurrent{};
};

struct MuxResult {
  int64_t frames = 0;
  int width = 0, height = 0;
  double duration = 0;               // seconds of video (and of audio)
  int64_t segmentsJoined = 0;        // taken from segmentsDir as they were
  int64_t segmentsEncoded = 0;       // encoded by this mux
  int64_t segmentsLeft = 0;          // shared segments whose other frames were not there yet
};

// Throws InputError naming the first missing or mismatched frame before anything is written
// at the output path; a failure midway leaves the output path as it was.
MuxResult muxClip(const MuxRequest& request);

}  // namespace animconv::video
