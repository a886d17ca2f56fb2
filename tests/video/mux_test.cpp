// What the muxer refuses, and what it leaves behind when it does.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.h"
#include "synthetic_media.h"
#include "test_support.h"
#include "render/frame_files.h"
#include "video/mux.h"

namespace fs = std::filesystem;
using namespace animconv;

TEST_CASE("a missing frame is named and nothing is written at the output path") {
  const fs::path dir = test::scratchDir("video-missing-frame");
  test::writeTestFrames(dir / "frames", 0, 10, 64, 36);
  test::writeWav16(dir / "speech.wav", test::voiceLikeSignal(16000, 0.5), 16000);
  fs::remove(dir / "frames" / "00004.png");
  video::MuxRequest r{dir / "frames", dir / "speech.wav", dir / "clip.mp4", video::clipRange(0.3, 30, std::nullopt)};
  r.quiet = true;
  REQUIRE(r.clip.frames() == 9);
  try {
    video::muxClip(r);
    FAIL("muxClip accepted a clip with a missing frame");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("00004.png") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(r.output));
  for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().extension() != ".mp4");
}

TEST_CASE("frames of another size or an odd size are refused") {
  const fs::path dir = test::scratchDir("video-frame-size");
  test::writeTestFrames(dir / "frames", 0, 3, 64, 36);
  test::writeTestFrames(dir / "frames", 3, 3, 80, 36);
  test::writeWav16(dir / "speech.wav", test::voiceLikeSignal(16000, 0.2), 16000);
  video::MuxRequest r{dir / "frames", dir / "speech.wav", dir / "clip.mp4", video::clipRange(0.2, 30, std::nullopt)};
  r.quiet = true;
  CHECK_THROWS_WITH(video::muxClip(r), Catch::Contains("00003.png: 80x36"));
  CHECK_FALSE(fs::exists(r.output));

  test::writeTestFrames(dir / "odd", 0, 6, 65, 37);
  r.framesDir = dir / "odd";
  CHECK_THROWS_WITH(video::muxClip(r), Catch::Contains("even width and height"));
  CHECK_FALSE(fs::exists(r.output));
}

TEST_CASE("a stale temporary from an interrupted mux is removed, the finished file kept") {
  const fs::path dir = test::scratchDir("video-stale");
  test::writeTestFrames(dir / "frames", 0, 6, 64, 36);
  test::writeWav16(dir / "speech.wav", test::voiceLikeSignal(16000, 0.2), 16000);
  { std::ofstream(dir / ".clip.mp4.tmp-99999") << "half an MP4"; }
  video::MuxRequest r{dir / "frames", dir / "speech.wav", dir / "clip.mp4", video::clipRange(0.2, 30, std::nullopt)};
  r.quiet = true;
  video::muxClip(r);
  CHECK(fs::exists(r.output));
  CHECK_FALSE(fs::exists(dir / ".clip.mp4.tmp-99999"));
}

TEST_CASE("the clip covers the conversation, or the frames asked for") {
  const auto all = video::clipRange(2.5, 30, std::nullopt);
  CHECK(all.first == 0);
  CHECK(all.last == 74);
  CHECK(all.duration() == Approx(2.5));
  const auto part = video::clipRange(2.5, 30, std::pair<int64_t, int64_t>{10, 500});
  CHECK(part.first == 10);
  CHECK(part.last == 74);  // clamped to the conversation
  CHECK(part.start() == Approx(10.0 / 30));
  CHECK_THROWS_AS(video::clipRange(2.5, 30, std::pair<int64_t, int64_t>{75, 80}), InputError);
  CHECK(render::framePath("frames", 7) == fs::path("frames/00007.png"));
}

TEST_CASE("a mux whose MP4 cannot be put in place says its loop stopped, not done") {
  const fs::path dir = test::scratchDir("video-commit-fails");
  test::writeTestFrames(dir / "frames", 0, 6, 64, 36);
  test::writeWav16(dir / "speech.wav", test::voiceLikeSignal(16000, 0.2), 16000);
  // A folder with a file in it where the MP4 goes: the rename of the finished file fails.
  fs::create_directories(dir / "clip.mp4");
  { std::ofstream(dir / "clip.mp4" / "keep") << "a user's file"; }
  video::MuxRequest r{dir / "frames", dir / "speech.wav", dir / "clip.mp4", video::clipRange(0.2, 30, std::nullopt)};
  const std::string printed = test::stderrOf("video-commit-fails-stderr", [&] { CHECK_THROWS_AS(video::muxClip(r), Error); });
  CHECK_THAT(printed, Catch::Contains("mux: 6/6 stopped after"));
  CHECK_THAT(printed, !Catch::Contains("done"));
  CHECK(fs::exists(dir / "clip.mp4" / "keep"));
  for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}
