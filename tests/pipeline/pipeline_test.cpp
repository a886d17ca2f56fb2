// `animconv run` on half a second of the bank dialogue, every stage for real, the MP4 looked
// at with ffprobe and decoded with ffmpeg.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bank_clip.h"
#include "media_probe.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

double number(const nlohmann::json& j, const char* key) { return std::stod(j.at(key).get<std::string>()); }

std::string textOf(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("run makes an MP4 of the bank scene on the speech clock, with subtitles and the score") {
  const fs::path dir = test::scratchDir("pipeline-clip");
  const double fps = scene::loadScene(test::kBankScene).render.fps;
  for (const char* stage : {"plan", "say", "speak"}) {
    const auto r = test::animconv(std::string(stage) + " " + test::kBankScene + " -q", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }
  const speech::Timeline timeline = speech::readTimeline(dir / "speech.json");
  const auto frames = test::voicedFrames(timeline, fps);
  const auto run = test::animconv(std::string("run ") + test::kBankScene + " --resolution 320x180 --spp 1 " +
                                      test::framesOption(frames),
                                  dir);
  INFO(run.output);
  REQUIRE(run.exitCode == 0);
  const fs::path mp4 = dir / "bank.mp4";
  REQUIRE(fs::exists(mp4));
  CHECK(run.output.find("bank.mp4: 0.50 s, 15 frames at 320x180") != std::string::npos);

  // One H.264 and one AAC stream, as long as the clip's stretch of the speech clock.
  const auto probe = test::ffprobe(mp4);
  REQUIRE(probe.at("streams").size() == 2);
  const auto& v = probe["streams"][0];
  const auto& a = probe["streams"][1];
  CHECK(v.at("codec_name") == "h264");
  CHECK(a.at("codec_name") == "aac");
  const double clipSeconds = test::kClipFrames / fps;
  CHECK(std::abs(number(probe.at("format"), "duration") - clipSeconds) < 1 / fps);
  CHECK(std::abs(number(a, "duration") - number(v, "duration")) < 1 / fps);
  const auto boxes = test::topLevelBoxes(mp4);
  CHECK(std::find(boxes.begin(), boxes.end(), "moov") < std::find(boxes.begin(), boxes.end(), "mdat"));

  // The eighth frame of the clip is the renderer's frame first + 7.
  test::decodeFrame(mp4, 7, dir / "decoded-07.png");
  const fs::path rendered = dir / "frames" / fmt::format("{:05d}.png", frames.first + 7);
  const double psnr = test::psnr(dir / "decoded-07.png", rendered);
  INFO("PSNR " << psnr << " dB against " << rendered);
  CHECK(psnr > 35);

  // The sound is speech.wav's stretch [first, last + 1) / fps, at the same instants.
  std::vector<float> wav = test::decodeAudio(dir / "speech.wav", 16000);
  const auto from = static_cast<size_t>(std::llround(frames.first / fps * 16000));
  const auto count = static_cast<size_t>(std::llround(clipSeconds * 16000));
  REQUIRE(wav.size() >= from + count);
  std::vector<float> expected(wav.begin() + static_cast<std::ptrdiff_t>(from),
                              wav.begin() + static_cast<std::ptrdiff_t>(from + count));
  double energy = 0;
  for (float x : expected) energy += double(x) * x;
  REQUIRE(energy / count > 1e-4);  // the clip is voiced: the comparison means something
  const auto c = test::bestCorrelation(expected, test::decodeAudio(mp4, 16000), 160);
  INFO("best lag " << c.lag << " samples, coefficient " << c.coefficient);
  CHECK(c.coefficient > 0.9);
  CHECK(std::abs(c.lag) <= 1);

  // Beside the MP4: the subtitles of the clip's turn and the picture of the score.
  const std::string srt = textOf(dir / "bank.srt");
  CHECK(srt.rfind("1\n00:00:00,000 --> ", 0) == 0);
  CHECK(srt.find(timeline.turns.at(0).speaker + ": ") != std::string::npos);
  auto png = OIIO::ImageInput::open((dir / "score.png").string());
  REQUIRE(png.get() != nullptr);
  CHECK(png->spec().width > 100 * timeline.duration);
  CHECK(fs::exists(dir / "run.json"));
}

TEST_CASE("run makes banca.mp4 of the bank in Italian, with Italian subtitles and BML in Italian") {
  const fs::path dir = test::scratchDir("pipeline-banca");
  const char* banca = "scenes/banca.json";
  const double fps = scene::loadScene(banca).render.fps;
  for (const char* stage : {"plan", "say", "speak"}) {
    const auto r = test::animconv(std::string(stage) + " " + banca + " -q", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }
  // Gilda's question, the second turn: "Ha un assegno in bianco?"
  const speech::Timeline timeline = speech::readTimeline(dir / "speech.json");
  const auto& question = timeline.turns.at(1);
  const auto first = static_cast<int64_t>(question.start * fps);
  const auto last = static_cast<int64_t>(question.end * fps);
  const auto run = test::animconv(std::string("run ") + banca + " --resolution 160x90 --spp 1 " +
                                      test::framesOption({first, last}),
                                  dir);
  INFO(run.output);
  REQUIRE(run.exitCode == 0);
  const fs::path mp4 = dir / "banca.mp4";
  REQUIRE(fs::exists(mp4));
  const auto probe = test::ffprobe(mp4);
  REQUIRE(probe.at("streams").size() == 2);
  CHECK(probe["streams"][0].at("codec_name") == "h264");
  CHECK(probe["streams"][1].at("codec_name") == "aac");
  // The subtitles in UTF-8, the question as the grammar said it.
  const std::string srt = textOf(dir / "banca.srt");
  CHECK(srt.find("Gilda: Ha un assegno in bianco?") != std::string::npos);
  const std::string bml = textOf(dir / "bml" / "turn-01.xml");
  CHECK(bml.find("xml:lang=\"it\"") != std::string::npos);
  CHECK(bml.find("assegno") != std::string::npos);
}
