#pragma once
// An MP4 file written with libavformat: one H.264 stream (libx264, yuv420p, tagged BT.709)
// and one AAC stream (48 kHz, planar float, one channel), on one clock: video frame k is
// the instant k / fps and audio sample n the instant n / sampleRate, both from 0, so the two
// streams start together. The index (moov) is moved before the media data (faststart) so a
// browser can play the file while it downloads. The video arrives as encoded segments
// (video/segment_encoder.h), their packets written one after the other.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "video/encoded_segment.h"
#include "video/h264_encoder.h"

namespace animconv::video {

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

  // The next segment of the video, whose first frame is frame `firstFrame` of the clip (the
  // frames before it written already): its packets with pts and dts moved by `firstFrame`.
  // Throws Error when the segment is not of this stream (another size, other parameter
  // sets), does not continue it, or its decode times would not increase across the join.
  void addVideoSegment(const EncodedSegment& segment, int64_t firstFrame);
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
