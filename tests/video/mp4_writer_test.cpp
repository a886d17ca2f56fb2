// The MP4 writer on inputs made here: streams, tags, box order, one clock, same bytes.
#include <catch2/catch.hpp>

#include "core/atomic_file.h"

#include <cmath>

#include "media_probe.h"
#include "synthetic_media.h"
#include "test_support.h"
#include "video/mux.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

// 37 frames at 30 fps (1.233 s) over a WAV of 1.22 s: the clip of a 1.22 s conversation.
video::MuxRequest syntheticClip(const fs::path& dir) { return test::syntheticClip(dir, 1.22); }

double number(const nlohmann::json& j, const char* key) { return std::stod(j.at(key).get<std::string>()); }

// The MP4's sound is `wav`'s, within a sample (searched over +-10 ms).
void checkSameSound(const std::vector<float>& wav, const std::vector<float>& mp4) {
  const auto c = test::bestCorrelation(wav, mp4, 160);
  INFO("best lag " << c.lag << " samples, coefficient " << c.coefficient);
  CHECK(c.coefficient > 0.95);
  CHECK(std::abs(c.lag) <= 1);
}


}  // namespace

TEST_CASE("mux writes one H.264 and one AAC stream on one clock, index first") {
  const fs::path dir = test::scratchDir("video-streams");
  const video::MuxRequest r = syntheticClip(dir);
  REQUIRE(r.clip.frames() == 37);
  const video::MuxResult result = video::muxClip(r);
  CHECK(result.frames == 37);

  const auto probe = test::ffprobe(r.output);
  REQUIRE(probe.at("streams").size() == 2);
  const auto& v = probe["streams"][0];
  const auto& a = probe["streams"][1];
  CHECK(v.at("codec_name") == "h264");
  CHECK(v.at("pix_fmt") == "yuv420p");
  CHECK(v.at("width") == 160);
  CHECK(v.at("height") == 90);
  CHECK(v.at("color_space") == "bt709");
  CHECK(v.at("color_primaries") == "bt709");
  CHECK(v.at("color_transfer") == "bt709");
  CHECK(v.at("r_frame_rate") == "30/1");
  CHECK(v.at("nb_frames") == "37");
  CHECK(a.at("codec_name") == "aac");
  CHECK(a.at("sample_rate") == "48000");
  CHECK(a.at("sample_fmt") == "fltp");
  CHECK(a.at("channels") == 1);

  const double frame = 1.0 / 30;
  // Both streams start at zero and end within one frame of each other and of the clip.
  CHECK(std::abs(number(v, "start_time")) < 1e-6);
  CHECK(std::abs(number(a, "start_time")) < 1e-6);
  CHECK(std::abs(number(v, "duration") - 37 * frame) < 1e-3);
  CHECK(std::abs(number(a, "duration") - number(v, "duration")) < frame);
  CHECK(std::abs(number(probe.at("format"), "duration") - 1.22) < frame);

  const auto boxes = test::topLevelBoxes(r.output);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  REQUIRE(moov != boxes.end());
  REQUIRE(mdat != boxes.end());
  CHECK(moov < mdat);  // faststart
}

TEST_CASE("a decoded frame matches the PNG it was made from") {
  const fs::path dir = test::scratchDir("video-psnr");
  const video::MuxRequest r = syntheticClip(dir);
  video::muxClip(r);
  test::decodeFrame(r.output, 20, dir / "decoded-20.png");
  const double same = test::psnr(dir / "decoded-20.png", r.framesDir / "00020.png");
  const double next = test::psnr(dir / "decoded-20.png", r.framesDir / "00021.png");
  INFO("PSNR against frame 20: " << same << " dB, against frame 21: " << next << " dB");
  CHECK(same > 35);
  CHECK(same > next + 3);  // it is frame 20, not a neighbour
}

TEST_CASE("the decoded audio is the WAV's, at the same instants") {
  const fs::path dir = test::scratchDir("video-audio");
  const video::MuxRequest r = syntheticClip(dir);
  video::muxClip(r);
  const std::vector<float> wav = test::decodeAudio(r.wav, 16000);
  const std::vector<float> mp4 = test::decodeAudio(r.output, 16000);
  REQUIRE(mp4.size() >= wav.size());
  checkSameSound(wav, mp4);
}

TEST_CASE("a clip from frame 12 on carries the sound from 0.4 s on") {
  const fs::path dir = test::scratchDir("video-range");
  video::MuxRequest r = syntheticClip(dir);
  r.clip = video::clipRange(1.22, 30, std::pair<int64_t, int64_t>{12, 29});
  video::muxClip(r);
  const auto probe = test::ffprobe(r.output);
  CHECK(std::abs(number(probe.at("format"), "duration") - 18.0 / 30) < 1.0 / 30);
  std::vector<float> wav = test::decodeAudio(r.wav, 16000);
  wav.erase(wav.begin(), wav.begin() + 6400);  // 0.4 s
  wav.resize(9600);                            // 0.6 s
  checkSameSound(wav, test::decodeAudio(r.output, 16000));
}

TEST_CASE("the same frames and sound give the same bytes") {
  const fs::path dir = test::scratchDir("video-determinism");
  video::MuxRequest r = syntheticClip(dir);
  video::muxClip(r);
  const std::string first = readFile(r.output);
  r.output = dir / "again.mp4";
  video::muxClip(r);
  CHECK(first == readFile(r.output));
}
