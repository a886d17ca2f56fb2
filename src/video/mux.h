#pragma once
// The mux stage's work: the clip's frames (frames/NNNNN.png) and the same stretch of
// speech.wav into one MP4, written under a temporary name and renamed when complete.
#include <filesystem>
#include <string>
#include <functional>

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
};

struct MuxResult {
  int64_t frames = 0;
  int width = 0, height = 0;
  double duration = 0;               // seconds of video (and of audio)
};

// Throws InputError naming the first missing or mismatched frame before anything is written
// at the output path; a failure midway leaves the output path as it was.
MuxResult muxClip(const MuxRequest& request);

// Removes what an interrupted mux left: ".bank.mp4.tmp-<pid>" beside the output.
void removeStaleTemporaries(const std::filesystem::path& output);

}  // namespace animconv::video
