#pragma once
// What an MP4 holds, read back with libavformat: for the run's summary line, which reports
// the file as written rather than as intended.
#include <cstdint>
#include <filesystem>

namespace animconv::video {

struct Mp4Info {
  double duration = 0;     // seconds
  int64_t frames = 0;      // video frames
  int width = 0, height = 0;
  double fps = 0;
  bool hasAudio = false;
};

Mp4Info readMp4Info(const std::filesystem::path& mp4);

}  // namespace animconv::video
