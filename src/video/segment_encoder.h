#pragma once
// One segment of a clip's video (video/clip.h), encoded by a fresh libx264 encoder
// (video/h264_encoder.h) from 8-bit RGB pictures: it starts at a key frame and refers to no
// picture outside itself (a closed GOP), so segments encoded anywhere join into one stream.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "video/encoded_segment.h"
#include "video/h264_encoder.h"

namespace animconv::video {

class SegmentEncoder {
 public:
  SegmentEncoder(const VideoSettings& settings, std::string key);
  ~SegmentEncoder();
  SegmentEncoder(const SegmentEncoder&) = delete;
  SegmentEncoder& operator=(const SegmentEncoder&) = delete;

  // The next picture: 8-bit RGB rows `stride` bytes apart, width x height as configured.
  // The RGB is converted with the BT.709 matrix into limited range, as the stream is tagged.
  void addFrame(const uint8_t* rgb, std::ptrdiff_t stride);
  // Flushes the encoder: the segment, every packet with pts and dts from its first frame.
  EncodedSegment finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The libx264 build this process encodes with, as libx264 names itself in the first packet
// it writes ("x264 - core 164 r3095 baee400"), found once from a one-frame probe. Another
// build writes other bytes for the same pictures, so a segment's key names it (video/mux.cpp):
// a segment file from a node with another libx264 is encoded again, not joined.
const std::string& libx264Build();

}  // namespace animconv::video
