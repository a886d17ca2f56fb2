#pragma once
// libx264 as every video segment is encoded (video/clip.h): yuv420p tagged BT.709 in limited
// range, a fixed thread count, global headers (the SPS and PPS in the stream's extradata,
// not repeated in the packets). Every encoder opened with the same settings has the same
// extradata, so segments encoded by different processes or machines join into one stream.
#include <string>

extern "C" {
struct AVCodecContext;
}

namespace animconv::video {

struct VideoSettings {
  int width = 0, height = 0;   // even: yuv420p halves both for the chroma planes
  double fps = 30;
  int crf = 20;                // libx264's constant rate factor (scene.render.crf)
  // A fixed thread count rather than "all cores": libx264's output depends on its thread
  // count, so a fixed one makes the bytes the same on every machine.
  int threads = 2;
  std::string preset = "medium";
};

// A libx264 encoder opened with these settings, its time base 1 / fps. Throws InputError for
// an odd size, Error when libavcodec has no libx264. Free with avcodec_free_context.
AVCodecContext* openH264Encoder(const VideoSettings& settings);

}  // namespace animconv::video
