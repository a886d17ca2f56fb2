#pragma once
// Looking at an MP4 from outside, with Debian's ffmpeg tools rather than the code under test:
// ffprobe's streams and format, the file's top-level boxes, frames and sound decoded by ffmpeg.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace animconv::test {

// `ffprobe -show_streams -show_format -of json`.
nlohmann::json ffprobe(const std::filesystem::path& file);

// The video stream's packets in file order, as `ffprobe -show_packets` reads them: times in
// frames (pts, dts rounded from seconds at `fps`) and the key frame flag.
struct ProbedPacket {
  int64_t pts = 0, dts = 0;
  bool key = false;
};
std::vector<ProbedPacket> videoPackets(const std::filesystem::path& file, double fps);

// What `ffmpeg -v error -i FILE -f null -` prints while decoding every frame and sample:
// empty for a stream that decodes cleanly.
std::string decodeErrors(const std::filesystem::path& file);

// The types of the file's top-level ISO BMFF boxes in order: "ftyp", "moov", "mdat", ...
std::vector<std::string> topLevelBoxes(const std::filesystem::path& file);

// Frame `index` decoded by ffmpeg and written as an RGB PNG.
void decodeFrame(const std::filesystem::path& mp4, int index, const std::filesystem::path& png);

// The audio decoded by ffmpeg, mono float at `sampleRate`.
std::vector<float> decodeAudio(const std::filesystem::path& media, int sampleRate);

// PSNR in dB of two images of the same size (OpenImageIO's compare).
double psnr(const std::filesystem::path& a, const std::filesystem::path& b);

// Normalised cross-correlation of b against a at lags -maxLag..maxLag (b[n + lag] ~ a[n]);
// returns the best lag and its coefficient.
struct Correlation {
  int lag = 0;
  double coefficient = 0;
};
Correlation bestCorrelation(const std::vector<float>& a, const std::vector<float>& b, int maxLag);

}  // namespace animconv::test
