#include "video/mux.h"

extern "C" {
#include <libavcodec/version.h>
}

#include <fmt/core.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_files.h"
#include "core/png_file.h"
#include "core/progress.h"
#include "render/frame_files.h"
#include "video/frame_stream.h"
#include "video/encoded_segment.h"
#include "video/mp4_writer.h"
#include "video/segment_encoder.h"
#include "video/speech_audio.h"

namespace animconv::video {
namespace fs = std::filesystem;
using render::framePath;
namespace {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // rows of width * 3 bytes
  PngReadBuffers png;           // the PNG reader's, reused with the pixels
};

// The first three channels as 8-bit RGB, whatever the PNG holds (RGB, RGBA, 16-bit).
// Into `img`, reusing its buffer: a frame's worth of fresh pages per frame cost the mux more
// in page faults than decoding the PNG.
void readFrameInto(const fs::path& path, RgbImage& img) {
  // The render's own PNGs without OpenImageIO (core/png_file.h); any other through it.
  if (readPngRgb8(path, img.width, img.height, img.pixels, img.png)) return;
  int channels = 0;
  const std::string error = image_files::oiio().readRgb8(path.string(), img.width, img.height, channels, img.pixels);
  if (!error.empty()) throw InputError(path.string() + ": cannot read the frame: " + error);
  if (channels < 3)
    throw InputError(fmt::format("{}: expected an RGB frame, found {} channel(s)", path.string(), channels));
}

// Every frame the mux will encode must be there before it starts: a missing one means the
// render stage did not finish (or rendered another range).
void requireFrames(const MuxRequest& r, const ClipRange& frames) {
  for (int64_t f = frames.first; f <= frames.last; ++f)
    if (!fs::exists(framePath(r.framesDir, f)))
      throw InputError(fmt::format("{}: missing (frames {}:{} are needed; run 'animconv render' first)",
                                   framePath(r.framesDir, f).string(), r.clip.first, r.clip.last));
}

// A segment's frames, in order, from frames/: decoding PNGs costs more than encoding them,
// so they are decoded eight at a time on all cores, the next eight while these encode, into
// buffers reused from batch to batch.
class FramesOnDisk {
 public:
  FramesOnDisk(const MuxRequest& r, const ClipRange& frames) : r_(r), frames_(frames) {
    decoding_ = decode(frames.first, 0);
  }
  ~FramesOnDisk() {
    if (decoding_.valid()) decoding_.wait();
  }

  const RgbImage& frame(int64_t f) {
    const int64_t inBatch = (f - frames_.first) % kBatch, batch = (f - frames_.first) / kBatch;
    if (inBatch == 0) {
      decoding_.get();
      if (f + kBatch <= frames_.last) decoding_ = decode(f + kBatch, static_cast<size_t>((batch + 1) % 2));
    }
    return batches_[batch % 2][static_cast<size_t>(inBatch)];
  }

 private:
  static constexpr int64_t kBatch = 8;

  std::future<void> decode(int64_t start, size_t buffers) {
    return std::async(std::launch::async, [this, start, buffers] {
      const int64_t n = std::min(kBatch, frames_.last + 1 - start);
      tbb::parallel_for(int64_t{0}, n, [&](int64_t i) {
        readFrameInto(framePath(r_.framesDir, start + i), batches_[buffers][static_cast<size_t>(i)]);
      });
    });
  }

  const MuxRequest& r_;
  ClipRange frames_;
  std::vector<RgbImage> batches_[2] = {std::vector<RgbImage>(kBatch), std::vector<RgbImage>(kBatch)};
  std::future<void> decoding_;
};

// The clip's frames as `animconv run` hands them over (video/frame_stream.h): rendered ones
// with their pixels, those already on disk by number. Frames outside the clip are passed by.
class StreamedFrames {
 public:
  explicit StreamedFrames(const MuxRequest& r) : r_(r) {}

  const RgbImage& frame(int64_t f) {
    while (true) {
      if (!readStreamedFrame(r_.streamFd, record_))
        throw Error(fmt::format("the run stopped handing over frames before frame {}", f));
      if (record_.frame == f) break;
      if (record_.frame > f) throw Error(fmt::format("the run handed over frame {} before frame {}", record_.frame, f));
    }
    if (record_.onDisk) {
      readFrameInto(framePath(r_.framesDir, f), image_);
    } else {
      image_.width = record_.width, image_.height = record_.height;
      std::swap(image_.pixels, record_.rgb);
    }
    return image_;
  }

  // Reads the stream up to frame f, which is then on disk: a shared segment's part in this
  // chunk is drawn (video/mux.h).
  void passThrough(int64_t f) {
    while (record_.frame < f)
      if (!readStreamedFrame(r_.streamFd, record_))
        throw Error(fmt::format("the run stopped handing over frames before frame {}", f));
  }

  // Reads what is left of the stream, so that the render handing it over never finds the
  // pipe closed: a farm task's mux needs only the frames of its own segments and of its
  // part of the shared ones.
  void drain() {
    while (readStreamedFrame(r_.streamFd, record_)) {
    }
  }

 private:
  const MuxRequest& r_;
  StreamedFrame record_;
  RgbImage image_;
};

// What a segment is made from, and by what: the frames' key, its frames, the encoder and its
// settings. A segment file with another key is encoded again.
std::string segmentKey(const MuxRequest& r, const ClipRange& segment) {
  return fmt::format("{} | frames {}:{} at {} fps | libx264 crf {}, preset {}, {} threads | {} | {}", r.framesKey,
                     segment.first, segment.last, segment.fps, r.crf, r.preset, VideoSettings{}.threads,
                     LIBAVCODEC_IDENT, libx264Build());
}

// The mux's frames: handed over by run, or read from frames/ a segment at a time (a shared
// segment's always: part of it was drawn by another task).
class FrameSource {
 public:
  explicit FrameSource(const MuxRequest& r) : r_(r) {}
  void startSegment(const ClipRange& segment, bool fromDisk = false) {
    onDisk_.reset();  // its decoder thread ends before the next one starts
    if (r_.streamFd >= 0 && !fromDisk) {
      if (!streamed_) streamed_.emplace(r_);
    } else {
      onDisk_ = std::make_unique<FramesOnDisk>(r_, segment);
    }
  }
  const RgbImage& frame(int64_t f) { return onDisk_ ? onDisk_->frame(f) : streamed_->frame(f); }
  // Waits until frame f is on disk: handed over by the render, which writes it first.
  void passThrough(int64_t f) {
    if (r_.streamFd < 0) return;
    if (!streamed_) streamed_.emplace(r_);
    streamed_->passThrough(f);
  }
  void finish() {
    onDisk_.reset();
    if (r_.streamFd >= 0) {
      if (!streamed_) streamed_.emplace(r_);
      streamed_->drain();
    }
  }

 private:
  const MuxRequest& r_;
  // Held by pointer, not in an optional: GCC 12 cannot see through an optional holding a
  // std::future and warns of an uninitialised read that never happens.
  std::unique_ptr<FramesOnDisk> onDisk_;
  std::optional<StreamedFrames> streamed_;
};

}  // namespace

namespace {

// A segment to make, and whether this mux holds only part of its frames (video/mux.h).
struct SegmentToMake {
  ClipRange range;
  bool shared = false;
};

// The clip's segments this mux makes: all of them, or those within segmentsWithin (a farm
// task's share) with those it shares with the chunks beside it, after what a killed task left
// of its own temporaries is removed (never those of a shared segment, which the task beside
// may be writing; the mux job, alone in the run folder, removes those) and the frames a
// segment needs are checked.
std::vector<SegmentToMake> segmentsToMake(const MuxRequest& r, bool useSegmentFiles) {
  if (r.segmentsWithin && !useSegmentFiles) throw Error("muxClip: segmentsWithin needs segmentsDir and framesKey");
  const int64_t segmentFrames = r.segmentFrames > 0 ? r.segmentFrames : segmentFramesFor(r.clip.fps);
  std::vector<SegmentToMake> segments;
  for (const ClipRange& s : clipSegments(r.clip, segmentFrames)) {
    if (!r.segmentsWithin) {
      segments.push_back({s});
      continue;
    }
    const auto [first, last] = *r.segmentsWithin;
    if (s.last < first || s.first > last) continue;
    segments.push_back({s, s.first < first || s.last > last});
  }
  for (const SegmentToMake& s : segments)
    if (useSegmentFiles && (r.segmentsWithin ? !s.shared : r.streamFd < 0))
      removeStaleTemporaries(segmentPath(r.segmentsDir, s.range.first));
  if (r.streamFd < 0)
    for (const SegmentToMake& s : segments)
      if (!s.shared && (!useSegmentFiles || !fs::exists(segmentPath(r.segmentsDir, s.range.first))))
        requireFrames(r, s.range);
  return segments;
}

// One segment encoded from its frames, all of the clip's first frame's size.
EncodedSegment encodeSegment(const MuxRequest& r, const ClipRange& s, FrameSource& source, VideoSettings& vs,
                             MuxResult& result, bool keyed, ProgressReporter& progress, bool fromDisk = false) {
  source.startSegment(s, fromDisk);
  const RgbImage& first = source.frame(s.first);
  if (result.width == 0) result.width = first.width, result.height = first.height;
  vs.width = result.width, vs.height = result.height;
  SegmentEncoder encoder(vs, keyed ? segmentKey(r, s) : std::string());
  for (int64_t f = s.first; f <= s.last; ++f) {
    const RgbImage& img = f == s.first ? first : source.frame(f);
    if (img.width != result.width || img.height != result.height)
      throw InputError(fmt::format("{}: {}x{}, but the clip's first frame is {}x{}", framePath(r.framesDir, f).string(),
                                   img.width, img.height, result.width, result.height));
    encoder.addFrame(img.pixels.data(), static_cast<std::ptrdiff_t>(img.width) * 3);
    progress.update();
  }
  return encoder.finish();
}

// A segment shared with the chunks beside this one: once this chunk's part of it is on disk,
// encoded from frames/ when every frame of it is there and current. Each task sharing it
// looks only after its own part is written, so the last of them to get there finds them all;
// when a task fails before its part, the mux job encodes the segment.
void makeSharedSegment(const MuxRequest& r, const ClipRange& s, FrameSource& source, VideoSettings& vs,
                       MuxResult& result, ProgressReporter& progress) {
  source.passThrough(std::min(s.last, r.segmentsWithin->second));
  const fs::path file = segmentPath(r.segmentsDir, s.first);
  const std::string key = segmentKey(r, s);
  if (readSegmentFile(file, key)) {
    ++result.segmentsJoined;
    progress.update(s.frames());
    return;
  }
  for (int64_t f = s.first; f <= s.last; ++f) {
    const bool there = r.frameIsCurrent ? r.frameIsCurrent(f) : fs::exists(framePath(r.framesDir, f));
    if (!there) {
      ++result.segmentsLeft;
      progress.update(s.frames());
      return;
    }
  }
  writeSegmentFile(file, encodeSegment(r, s, source, vs, result, true, progress, true));
  ++result.segmentsEncoded;
}

}  // namespace

MuxResult muxClip(const MuxRequest& r) {
  const bool useSegmentFiles = !r.framesKey.empty() && !r.segmentsDir.empty();
  const std::vector<SegmentToMake> segments = segmentsToMake(r, useSegmentFiles);
  auto segmentFile = [&](const ClipRange& s) { return segmentPath(r.segmentsDir, s.first); };

  std::optional<SpeechAudio> audio;
  std::optional<AtomicFile> file;
  std::optional<Mp4Writer> writer;
  if (!r.segmentsWithin) {
    audio.emplace(loadSpeechAudio(r.wav));
    removeStaleTemporaries(r.output);
    file.emplace(r.output);
  }
  VideoSettings vs;
  vs.fps = r.clip.fps;
  vs.crf = r.crf;
  vs.preset = r.preset;
  AudioSettings as;
  MuxResult result{r.clip.frames(), 0, 0, r.clip.duration()};
  FrameSource source(r);
  int64_t total = 0;
  for (const SegmentToMake& s : segments) total += s.range.frames();
  ProgressReporter progress(r.segmentsWithin ? "encode" : "mux", total, r.quiet);
  // The sound of the clip's frames up to the end of each segment, after its video: the two
  // streams stay interleaved, and the calls are the same whether a segment was encoded here
  // or joined from a file, so the bytes are too.
  const auto clipStartSample = static_cast<int64_t>(std::llround(r.clip.start() * as.sampleRate));
  int64_t audioSent = 0;
  for (const auto& [s, shared] : segments) {
    if (shared) {
      makeSharedSegment(r, s, source, vs, result, progress);
      continue;
    }
    std::optional<EncodedSegment> segment;
    if (useSegmentFiles) segment = readSegmentFile(segmentFile(s), segmentKey(r, s));
    if (segment) {
      ++result.segmentsJoined;
      progress.update(s.frames());
    } else {
      segment = encodeSegment(r, s, source, vs, result, useSegmentFiles, progress);
      ++result.segmentsEncoded;
      if (r.segmentsWithin) writeSegmentFile(segmentFile(s), *segment);
    }
    if (r.segmentsWithin) continue;
    if (result.width == 0) result.width = segment->width, result.height = segment->height;
    if (!writer) {
      vs.width = result.width, vs.height = result.height;
      writer.emplace(file->tempPath(), vs, as, r.output);
    }
    writer->addVideoSegment(*segment, s.first - r.clip.first);
    const double upTo = static_cast<double>(s.last + 1 - r.clip.first) / r.clip.fps;
    const auto target = static_cast<int64_t>(std::llround(upTo * as.sampleRate));
    const std::vector<float> span = audioSpan(*audio, clipStartSample + audioSent, target - audioSent);
    writer->addAudio(span.data(), span.size());
    audioSent = target;
  }
  source.finish();
  if (writer) {
    writer->finish();
    writer.reset();
    file->commit();
  }
  progress.done();  // only once the MP4 is whole: a full disk at its index is a stop, not "done"
  return result;
}

}  // namespace animconv::video
