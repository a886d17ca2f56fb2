#pragma once
// An MP4 file written with libavformat: one H.264 stream (libx264, yuv420p, tagged BT.709)
// and one AAC stream (48 kHz, planar float, one channel), on one clock: video frame k is
// the instant k / fps and audio sample n the instant n / sampleRate, both from 0, so the two
// streams start together. The index (moov) is moved before the media data (faststart) so a
// browser can play the file while it downloads.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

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

struct AudioSettings {
  int sampleRate = 48000;
  int64_t bitRate = 96000;     // one voice
};

class Mp4Writer {
 public:
  // Writes `path`; errors name `shownAs` instead when given (the target of a temporary path).
  Mp4Writer(const std::filesystem::path& path, const VideoSettings& video, const AudioSettings& audio,
            const std::filesystem::path& shownAs = {});
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // The next picture: 8-bit RGB rows `stride` bytes apart, width x height as configured.
  void addVideoFrame(const uint8_t* rgb, std::ptrdiff_t stride);
  // Mono samples continuing the audio track; the encoder receives them in chunks of exactly
  // its frame_size, but for the last one, which AAC takes short (AV_CODEC_CAP_SMALL_LAST_FRAME)
  // so that the sound ends where the pictures do.
  void addAudio(const float* samples, size_t count);
  // Flushes both encoders and writes the index; the file is complete only after this.
  void finish();

  int64_t videoFrames() const;
  int64_t audioSamples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace animconv::video
