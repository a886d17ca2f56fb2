#pragma once
// One segment of a clip's video as libx264 encoded it (video/clip.h): its packets in decode
// order with pts and dts counted in frames from the segment's first frame, and the encoder's
// extradata. A farm task keeps the segments it encoded in segments/NNNNN.seg (NNNNN: the
// segment's first frame), for the mux to join; the file holds a key saying which frames, at
// which settings, under which encoder, it was made from, and the mux uses a segment only
// when the key is the one it would make itself.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace animconv::video {

struct SegmentPacket {
  int64_t pts = 0, dts = 0, duration = 0;  // in frames, from the segment's first frame
  bool key = false;
  std::vector<uint8_t> data;
};

struct EncodedSegment {
  std::string key;
  int width = 0, height = 0;
  int64_t frames = 0;
  std::vector<uint8_t> extradata;          // the SPS and PPS: the same for every segment
  std::vector<SegmentPacket> packets;      // one a frame, in decode order
};

// segments/00040.seg for the segment that starts at frame 40.
std::filesystem::path segmentPath(const std::filesystem::path& segmentsDir, int64_t firstFrame);

// Writes under a temporary name renamed when complete (core/atomic_file.h), creating the folder.
void writeSegmentFile(const std::filesystem::path& path, const EncodedSegment& segment);

// The segment at `path` when it is there, whole and carries `key`; otherwise nothing, and
// `why` (when given) says what is wrong: "missing", "carries another key", "is damaged".
std::optional<EncodedSegment> readSegmentFile(const std::filesystem::path& path, const std::string& key,
                                              std::string* why = nullptr);

}  // namespace animconv::video
