#include "video/encoded_segment.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace animconv::video {
namespace fs = std::filesystem;
namespace {

// The layout: this magic line, then little-endian fields (the machines that share a
// render's storage are x86-64 or arm64, both little-endian), then the end mark, which a
// file cut short lacks.
constexpr char kMagic[] = "animconv video segment 1\n";
constexpr char kEnd[] = "end of segment\n";

class Writer {
 public:
  void bytes(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }
  void i64(int64_t v) { bytes(&v, sizeof v); }
  void blob(const void* p, size_t n) {
    i64(static_cast<int64_t>(n));
    bytes(p, n);
  }
  std::string& text() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool bytes(void* p, size_t n) {
    if (in_.size() - at_ < n) return false;
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool i64(int64_t& v) { return bytes(&v, sizeof v); }
  template <class Bytes>
  bool blob(Bytes& out) {
    int64_t n = 0;
    if (!i64(n) || n < 0 || static_cast<size_t>(n) > in_.size() - at_) return false;
    out.resize(static_cast<size_t>(n));
    return bytes(out.data(), out.size());
  }
  bool literal(std::string_view s) {
    if (in_.substr(at_, s.size()) != s) return false;
    at_ += s.size();
    return true;
  }
  bool atEnd() const { return at_ == in_.size(); }

 private:
  std::string_view in_;
  size_t at_ = 0;
};

}  // namespace

fs::path segmentPath(const fs::path& segmentsDir, int64_t firstFrame) {
  return segmentsDir / fmt::format("{:05d}.seg", firstFrame);
}

void writeSegmentFile(const fs::path& path, const EncodedSegment& s) {
  Writer w;
  w.bytes(kMagic, sizeof kMagic - 1);
  w.blob(s.key.data(), s.key.size());
  w.i64(s.width);
  w.i64(s.height);
  w.i64(s.frames);
  w.blob(s.extradata.data(), s.extradata.size());
  w.i64(static_cast<int64_t>(s.packets.size()));
  for (const SegmentPacket& p : s.packets) {
    w.i64(p.pts);
    w.i64(p.dts);
    w.i64(p.duration);
    w.i64(p.key ? 1 : 0);
    w.blob(p.data.data(), p.data.size());
  }
  w.bytes(kEnd, sizeof kEnd - 1);
  writeFileAtomic(path, w.text());
}

std::optional<EncodedSegment> readSegmentFile(const fs::path& path, const std::string& key, std::string* why) {
  auto fail = [why](const char* reason) -> std::optional<EncodedSegment> {
    if (why) *why = reason;
    return std::nullopt;
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail("missing");
  std::string text;
  try {
    text = readFile(path);
  } catch (const Error&) {
    return fail("cannot be read");
  }
  Reader r(text);
  EncodedSegment s;
  if (!r.literal({kMagic, sizeof kMagic - 1}) || !r.blob(s.key)) return fail("is damaged");
  if (s.key != key) return fail("carries another key");
  int64_t width = 0, height = 0, packets = 0;
  if (!r.i64(width) || !r.i64(height) || !r.i64(s.frames) || !r.blob(s.extradata) || !r.i64(packets) ||
      packets != s.frames || packets <= 0 || packets > (int64_t{1} << 24))
    return fail("is damaged");
  s.width = static_cast<int>(width), s.height = static_cast<int>(height);
  s.packets.resize(static_cast<size_t>(packets));
  for (SegmentPacket& p : s.packets) {
    int64_t keyFrame = 0;
    if (!r.i64(p.pts) || !r.i64(p.dts) || !r.i64(p.duration) || !r.i64(keyFrame) || !r.blob(p.data))
      return fail("is damaged");
    p.key = keyFrame != 0;
  }
  if (!r.literal({kEnd, sizeof kEnd - 1}) || !r.atEnd()) return fail("is damaged");
  return s;
}

}  // namespace animconv::video
