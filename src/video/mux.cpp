#include "video/mux.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "video/mp4_writer.h"
#include "video/speech_audio.h"

namespace animconv::video {
namespace fs = std::filesystem;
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

RgbImage readFrame(const fs::path& path) {
  RgbImage img;
  readFrameInto(path, img);
  return img;
}

// Every frame of the clip must be there before the muxer starts: a missing one means the
// render stage did not finish (or rendered another range).
void requireFrames(const MuxRequest& r) {
  for (int64_t f = r.clip.first; f <= r.clip.last; ++f)
    if (!fs::exists(framePath(r.framesDir, f)))
      throw InputError(fmt::format("{}: missing (frames {}:{} are needed; run 'animconv render' first)",
                                   framePath(r.framesDir, f).string(), r.clip.first, r.clip.last));
}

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
  requireFrames(r);
  const SpeechAudio audio = loadSpeechAudio(r.wav);
  const RgbImage first = readFrame(framePath(r.framesDir, r.clip.first));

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
    Mp4Writer writer(file.tempPath(), vs, as);
    ProgressReporter progress("mux", r.clip.frames(), r.quiet);
    // The sound of frame k is the stretch [k, k + 1) / fps of the clip: adding it frame by
    // frame keeps the two streams interleaved and on one clock.
    const auto clipStartSample = static_cast<int64_t>(std::llround(r.clip.start() * as.sampleRate));
    int64_t audioSent = 0;
    // PNG decoding costs more than encoding: the frames are decoded in batches on all cores,
    // the next batch while this one encodes, into buffers reused from batch to batch.
    static constexpr int64_t kBatch = 8;
    std::vector<RgbImage> batches[2] = {std::vector<RgbImage>(kBatch), std::vector<RgbImage>(kBatch)};
    auto decode = [&r](int64_t start, std::vector<RgbImage>* into) {
      return std::async(std::launch::async, [&r, start, into] {
        const int64_t n = std::min(kBatch, r.clip.last + 1 - start);
        tbb::parallel_for(int64_t{0}, n, [&](int64_t i) {
          readFrameInto(framePath(r.framesDir, start + i), (*into)[static_cast<size_t>(i)]);
        });
      });
    };
    std::future<void> decoding = decode(r.clip.first, &batches[0]);
    for (int64_t f = r.clip.first; f <= r.clip.last; ++f) {
      const int64_t inBatch = (f - r.clip.first) % kBatch, batch = (f - r.clip.first) / kBatch;
      if (inBatch == 0) {
        decoding.get();
        if (f + kBatch <= r.clip.last) decoding = decode(f + kBatch, &batches[(batch + 1) % 2]);
      }
      const RgbImage& img = batches[batch % 2][static_cast<size_t>(inBatch)];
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
