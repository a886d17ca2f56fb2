#include "media_probe.h"

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "test_support.h"

namespace animconv::test {
namespace fs = std::filesystem;

static std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json ffprobe(const fs::path& file) {
  // stderr is folded into the output by runCommand: silence it so only JSON remains.
  auto r = runCommand("ffprobe -v quiet -show_streams -show_format -of json " + quoted(file));
  if (r.exitCode != 0) throw std::runtime_error("ffprobe failed on " + file.string() + ": " + r.output);
  return nlohmann::json::parse(r.output);
}

std::vector<ProbedPacket> videoPackets(const fs::path& file, double fps) {
  auto r = runCommand("ffprobe -v quiet -select_streams v:0 -show_packets -show_entries packet=pts_time,dts_time,flags "
                      "-of json " + quoted(file));
  if (r.exitCode != 0) throw std::runtime_error("ffprobe failed on " + file.string() + ": " + r.output);
  std::vector<ProbedPacket> packets;
  const nlohmann::json probe = nlohmann::json::parse(r.output);
  for (const auto& p : probe.at("packets")) {
    auto frames = [&](const char* key) { return std::llround(std::stod(p.at(key).get<std::string>()) * fps); };
    packets.push_back({frames("pts_time"), frames("dts_time"), p.at("flags").get<std::string>().find('K') != std::string::npos});
  }
  return packets;
}

std::string decodeErrors(const fs::path& file) {
  auto r = runCommand("ffmpeg -nostdin -v error -i " + quoted(file) + " -f null - 2>&1");
  return r.exitCode == 0 ? r.output : "ffmpeg exit " + std::to_string(r.exitCode) + ": " + r.output;
}

std::vector<std::string> topLevelBoxes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> boxes;
  const auto fileSize = static_cast<uint64_t>(fs::file_size(file));
  uint64_t at = 0;
  while (at + 8 <= fileSize) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(h), 8);
    uint64_t size = (uint64_t{h[0]} << 24) | (uint64_t{h[1]} << 16) | (uint64_t{h[2]} << 8) | h[3];
    boxes.emplace_back(reinterpret_cast<char*>(h + 4), 4);
    if (size == 1) {  // 64-bit size follows the type
      in.read(reinterpret_cast<char*>(h + 8), 8);
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | h[i];
    } else if (size == 0) {
      size = fileSize - at;  // to the end of the file
    }
    if (size < 8) throw std::runtime_error("malformed box in " + file.string());
    at += size;
  }
  return boxes;
}

void decodeFrame(const fs::path& mp4, int index, const fs::path& png) {
  auto r = runCommand("ffmpeg -v error -y -i " + quoted(mp4) + " -vf 'select=eq(n\\," + std::to_string(index) +
                      ")' -frames:v 1 -pix_fmt rgb24 " + quoted(png));
  if (r.exitCode != 0 || !fs::exists(png)) throw std::runtime_error("ffmpeg could not decode a frame: " + r.output);
}

std::vector<float> decodeAudio(const fs::path& media, int sampleRate) {
  const fs::path raw = media.string() + ".f32";
  auto r = runCommand("ffmpeg -v error -y -i " + quoted(media) + " -map 0:a -ac 1 -ar " + std::to_string(sampleRate) +
                      " -f f32le " + quoted(raw));
  if (r.exitCode != 0) throw std::runtime_error("ffmpeg could not decode the audio: " + r.output);
  std::ifstream in(raw, std::ios::binary);
  std::vector<float> samples(fs::file_size(raw) / sizeof(float));
  in.read(reinterpret_cast<char*>(samples.data()), static_cast<std::streamsize>(samples.size() * sizeof(float)));
  return samples;
}

double psnr(const fs::path& a, const fs::path& b) {
  OIIO::ImageBuf A(a.string()), B(b.string());
  if (!A.read(0, 0, true, OIIO::TypeDesc::FLOAT) || !B.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error("cannot read " + a.string() + " or " + b.string());
  const auto& sa = A.spec();
  const auto& sb = B.spec();
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels < 3 || sb.nchannels < 3)
    throw std::runtime_error("images differ in size: " + a.string() + ", " + b.string());
  // Over the three colour channels, values 0..1: PSNR = 10 log10(1 / MSE).
  double sum = 0;
  float pa[4], pb[4];
  for (int y = 0; y < sa.height; ++y)
    for (int x = 0; x < sa.width; ++x) {
      A.getpixel(x, y, pa, 4);
      B.getpixel(x, y, pb, 4);
      for (int c = 0; c < 3; ++c) sum += double(pa[c] - pb[c]) * (pa[c] - pb[c]);
    }
  const double mse = sum / (3.0 * sa.width * sa.height);
  return mse > 0 ? 10 * std::log10(1 / mse) : 99;
}

Correlation bestCorrelation(const std::vector<float>& a, const std::vector<float>& b, int maxLag) {
  Correlation best{0, -2};
  for (int lag = -maxLag; lag <= maxLag; ++lag) {
    double ab = 0, aa = 0, bb = 0;
    for (size_t n = 0; n < a.size(); ++n) {
      const auto m = static_cast<int64_t>(n) + lag;
      if (m < 0 || m >= static_cast<int64_t>(b.size())) continue;
      ab += double(a[n]) * b[static_cast<size_t>(m)];
      aa += double(a[n]) * a[n];
      bb += double(b[static_cast<size_t>(m)]) * b[static_cast<size_t>(m)];
    }
    const double c = aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
    if (c > best.coefficient) best = {lag, c};
  }
  return best;
}

}  // namespace animconv::test
