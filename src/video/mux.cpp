#include "video/mux.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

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
    // Two buffers: the next frame's PNG is decoded on a second thread while this one encodes.
    RgbImage buffers[2] = {first, {}};
    std::future<void> reading;
    auto readAhead = [&](int64_t f) {
      if (f > r.clip.last) return;
      RgbImage& into = buffers[(f - r.clip.first) % 2];
      reading = std::async(std::launch::async, [&into, path = framePath(r.framesDir, f)] { readFrameInto(path, into); });
    };
    for (int64_t f = r.clip.first; f <= r.clip.last; ++f) {
      if (f > r.clip.first) reading.get();
      const RgbImage& img = buffers[(f - r.clip.first) % 2];
      readAhead(f + 1);  // into the other buffer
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
