#include "synthetic_media.h"

#include <OpenImageIO/imagebuf.h>
#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace animconv::test {
namespace fs = std::filesystem;

std::vector<float> voiceLikeSignal(int sampleRate, double seconds) {
  const auto n = static_cast<size_t>(std::llround(seconds * sampleRate));
  std::vector<float> s(n);
  double phase = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / sampleRate;
    const double f0 = 140 + 60 * t;                      // a slow rise, as in a question
    phase += 2 * M_PI * f0 / sampleRate;
    const double envelope = 0.5 * (1 - std::cos(2 * M_PI * 4.0 * t));  // four syllables a second
    s[i] = static_cast<float>(0.5 * envelope * (0.6 * std::sin(phase) + 0.3 * std::sin(2 * phase) + 0.15 * std::sin(3 * phase)));
  }
  return s;
}

static void put(std::ofstream& out, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.put(static_cast<char>((v >> (8 * i)) & 0xff));
}

void writeWav16(const fs::path& path, const std::vector<float>& samples, int sampleRate) {
  std::ofstream out(path, std::ios::binary);
  const auto dataBytes = static_cast<uint32_t>(samples.size() * 2);
  out.write("RIFF", 4);
  put(out, 36 + dataBytes, 4);
  out.write("WAVEfmt ", 8);
  put(out, 16, 4);
  put(out, 1, 2);  // PCM
  put(out, 1, 2);  // mono
  put(out, static_cast<uint32_t>(sampleRate), 4);
  put(out, static_cast<uint32_t>(sampleRate * 2), 4);
  put(out, 2, 2);
  put(out, 16, 2);
  out.write("data", 4);
  put(out, dataBytes, 4);
  for (float x : samples) {
    const auto v = static_cast<int16_t>(std::lround(std::clamp(x, -1.0f, 1.0f) * 32767));
    put(out, static_cast<uint16_t>(v), 2);
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void writeTestFrames(const fs::path& framesDir, int first, int count, int width, int height) {
  fs::create_directories(framesDir);
  for (int f = first; f < first + count; ++f) {
    OIIO::ImageBuf img(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
    const int sx = (f * 3) % (width - 20), sy = height / 3;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        float px[3] = {0.2f + 0.6f * x / width, 0.3f + 0.4f * y / height, 0.5f};
        if (x >= sx && x < sx + 20 && y >= sy && y < sy + 20) px[0] = 0.9f, px[1] = 0.85f, px[2] = 0.2f;
        img.setpixel(x, y, px);
      }
    const fs::path path = framesDir / fmt::format("{:05d}.png", f);
    if (!img.write(path.string())) throw std::runtime_error("cannot write " + path.string());
  }
}

video::MuxRequest syntheticClip(const fs::path& dir, double seconds) {
  video::MuxRequest r;
  r.framesDir = dir / "frames";
  r.wav = dir / "speech.wav";
  r.output = dir / "clip.mp4";
  r.clip = video::clipRange(seconds, 30, std::nullopt);
  r.quiet = true;
  writeTestFrames(r.framesDir, 0, static_cast<int>(r.clip.frames()), 160, 90);
  writeWav16(r.wav, voiceLikeSignal(16000, seconds), 16000);
  return r;
}

}  // namespace animconv::test
