#include "video/mux.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "render/frame_files.h"
#include "video/frame_stream.h"
#include "video/mp4_writer.h"
#include "video/speech_audio.h"

namespace animconv::video {
namespace fs = std::filesystem;
using render::framePath;
namespace {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // rows of width * 3 bytes
};

// The first three channels as 8-bit RGB, whatever the PNG holds (RGB, RGBA, 16-bit).
// Into `img`, reusing its buffer: a frame's worth of fresh pages per frame cost the mux more
// in page faults than decoding the PNG.
void readFrameInto(const fs::path& path, RgbImage& img) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string() + ": cannot read the frame: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3)
    throw InputError(fmt::format("{}: expected an RGB frame, found {} channel(s)", path.string(), spec.nchannels));
  img.width = spec.width;
  img.height = spec.height;
  img.pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, img.pixels.data()))
    throw InputError(path.string() + ": cannot read the frame: " + in->geterror());
}


// Every frame of the clip must be there before the muxer starts: a missing one means the
// render stage did not finish (or rendered another range).
void requireFrames(const MuxRequest& r) {
  for (int64_t f = r.clip.first; f <= r.clip.last; ++f)
    if (!fs::exists(framePath(r.framesDir, f)))
      throw InputError(fmt::format("{}: missing (frames {}:{} are needed; run 'animconv render' first)",
                                   framePath(r.framesDir, f).string(), r.clip.first, r.clip.last));
}


// The clip's frames, in order, from frames/: decoding PNGs costs more than encoding them,
// so they are decoded eight at a time on all cores, the next eight while these encode, into
// buffers reused from batch to batch.
class FramesOnDisk {
 public:
  explicit FramesOnDisk(const MuxRequest& r) : r_(r) { decoding_ = decode(r.clip.first, 0); }

  const RgbImage& frame(int64_t f) {
    const int64_t inBatch = (f - r_.clip.first) % kBatch, batch = (f - r_.clip.first) / kBatch;
    if (inBatch == 0) {
      decoding_.get();
      if (f + kBatch <= r_.clip.last) decoding_ = decode(f + kBatch, static_cast<size_t>((batch + 1) % 2));
    }
    return batches_[batch % 2][static_cast<size_t>(inBatch)];
  }

 private:
  static constexpr int64_t kBatch = 8;

  std::future<void> decode(int64_t start, size_t buffers) {
    return std::async(std::launch::async, [this, start, buffers] {
      const int64_t n = std::min(kBatch, r_.clip.last + 1 - start);
      tbb::parallel_for(int64_t{0}, n, [&](int64_t i) {
        readFrameInto(framePath(r_.framesDir, start + i), batches_[buffers][static_cast<size_t>(i)]);
      });
    });
  }

  const MuxRequest& r_;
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

 private:
  const MuxRequest& r_;
  StreamedFrame record_;
  RgbImage image_;
};

}  // namespace

void removeStaleTemporaries(const fs::path& output) {
  const fs::path dir = output.parent_path().empty() ? fs::path(".") : output.parent_path();
  if (!fs::is_directory(dir)) return;
  const std::string prefix = "." + output.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) {
      std::error_code ec;
      fs::remove(entry.path(), ec);
    }
}

MuxResult muxClip(const MuxRequest& r) {
  const bool streamed = r.streamFd >= 0;
  if (!streamed) requireFrames(r);
  const SpeechAudio audio = loadSpeechAudio(r.wav);
  std::optional<FramesOnDisk> onDisk;
  std::optional<StreamedFrames> handedOver;
  if (streamed) handedOver.emplace(r);
  else onDisk.emplace(r);
  auto frameAt = [&](int64_t f) -> const RgbImage& { return streamed ? handedOver->frame(f) : onDisk->frame(f); };
  // The first frame gives the video's size; it is copied, since the source reuses its buffer.
  const RgbImage first = frameAt(r.clip.first);

  removeStaleTemporaries(r.output);
  AtomicFile file(r.output);
  VideoSettings vs;
  vs.width = first.width;
  vs.height = first.height;
  vs.fps = r.clip.fps;
  vs.crf = r.crf;
  vs.preset = r.preset;
  AudioSettings as;
  MuxResult result{r.clip.frames(), first.width, first.height, r.clip.duration()};
  {
    Mp4Writer writer(file.tempPath(), vs, as, r.output);
    ProgressReporter progress("mux", r.clip.frames(), r.quiet);
    // The sound of frame k is the stretch [k, k + 1) / fps of the clip: adding it frame by
    // frame keeps the two streams interleaved and on one clock.
    const auto clipStartSample = static_cast<int64_t>(std::llround(r.clip.start() * as.sampleRate));
    int64_t audioSent = 0;
    for (int64_t f = r.clip.first; f <= r.clip.last; ++f) {
      const RgbImage& img = f == r.clip.first ? first : frameAt(f);
      if (img.width != first.width || img.height != first.height)
        throw InputError(fmt::format("{}: {}x{}, but the clip's first frame is {}x{}",
                                     framePath(r.framesDir, f).string(), img.width, img.height,
                                     first.width, first.height));
      writer.addVideoFrame(img.pixels.data(), static_cast<std::ptrdiff_t>(img.width) * 3);
      const double upTo = static_cast<double>(f + 1 - r.clip.first) / r.clip.fps;
      const auto target = static_cast<int64_t>(std::llround(upTo * as.sampleRate));
      const std::vector<float> span = audioSpan(audio, clipStartSample + audioSent, target - audioSent);
      writer.addAudio(span.data(), span.size());
      audioSent = target;
      progress.update();
    }
    writer.finish();
    progress.done();
  }
  file.commit();
  return result;
}

}  // namespace animconv::video
