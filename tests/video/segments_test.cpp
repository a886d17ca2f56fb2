// The video in segments (video/clip.h): each starts at a key frame, the joins keep decode
// times rising and every frame in place, and segments encoded apart, as farm tasks encode
// them, join to the bytes of one mux.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "media_probe.h"
#include "synthetic_media.h"
#include "test_support.h"
#include "render/frame_files.h"
#include "video/encoded_segment.h"
#include "video/mp4_writer.h"
#include "video/mux.h"
#include "video/segment_encoder.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

// 2.5 s at 30 fps: segments 0-29, 30-59, 60-74.
video::MuxRequest threeSegments(const fs::path& dir) { return test::syntheticClip(dir, 2.5); }

}  // namespace

TEST_CASE("a clip is cut into segments of a second from its first frame, a short remainder joined to the last") {
  const auto starts = [](const video::ClipRange& clip) {
    std::vector<std::pair<int64_t, int64_t>> out;
    for (const auto& s : video::clipSegments(clip, video::segmentFramesFor(clip.fps))) out.emplace_back(s.first, s.last);
    return out;
  };
  using R = std::vector<std::pair<int64_t, int64_t>>;
  CHECK(video::segmentFramesFor(30) == 30);
  CHECK(video::segmentFramesFor(23.976) == 24);
  CHECK(starts({0, 74, 30}) == R{{0, 29}, {30, 59}, {60, 74}});
  CHECK(starts({10, 100, 30}) == R{{10, 39}, {40, 69}, {70, 100}});  // 1 frame left: joined
  CHECK(starts({40, 60, 30}) == R{{40, 60}});
  CHECK(starts({5, 5, 30}) == R{{5, 5}});
}

TEST_CASE("segments join with every frame in place: key frames at their starts, rising decode times, a clean decode") {
  const fs::path dir = test::scratchDir("video-segment-joins");
  const video::MuxRequest r = threeSegments(dir);
  REQUIRE(r.clip.frames() == 75);
  video::muxClip(r);

  const auto packets = test::videoPackets(r.output, 30);
  REQUIRE(packets.size() == 75);
  std::set<int64_t> pts, keys;
  for (size_t i = 0; i < packets.size(); ++i) {
    pts.insert(packets[i].pts);
    if (packets[i].key) keys.insert(packets[i].pts);
    if (i > 0) CHECK(packets[i].dts > packets[i - 1].dts);  // across the joins too
    CHECK(packets[i].pts >= packets[i].dts);
  }
  CHECK(pts.size() == 75);
  CHECK(*pts.begin() == 0);
  CHECK(*pts.rbegin() == 74);
  for (int64_t start : {0, 30, 60}) CHECK(keys.count(start) == 1);
  CHECK(test::decodeErrors(r.output).empty());
  const auto probe = test::ffprobe(r.output);
  CHECK(probe.at("streams")[0].at("nb_frames") == "75");

  // The frames on both sides of each join are where they belong: closer to their own PNG
  // than to the neighbour's (the square moves 3 pixels a frame).
  for (int f : {29, 30, 59, 60}) {
    INFO("frame " << f);
    const fs::path decoded = dir / ("decoded-" + std::to_string(f) + ".png");
    test::decodeFrame(r.output, f, decoded);
    const double own = test::psnr(decoded, render::framePath(r.framesDir, f));
    CHECK(own > 30);  // the last frames of a segment are P or B frames at CRF 20
    CHECK(own > test::psnr(decoded, render::framePath(r.framesDir, f + 1)));
    CHECK(own > test::psnr(decoded, render::framePath(r.framesDir, f - 1)));
  }
}

TEST_CASE("segments encoded apart, as farm tasks encode them, join to the bytes of one mux") {
  const fs::path dir = test::scratchDir("video-segments-apart");
  video::MuxRequest whole = threeSegments(dir);
  video::muxClip(whole);
  const std::string expected = readFile(whole.output);
  fs::remove(whole.output);

  video::MuxRequest task = whole;
  task.segmentsDir = dir / "segments";
  task.framesKey = "frames of the test";
  task.segmentsWithin = std::pair<int64_t, int64_t>{0, 44};  // segment 0-29, and 30-44 of 30-59
  // Frames 45 on are not drawn yet (the chunk beside has not got there): segment 30-59,
  // shared with it, is left to that chunk.
  task.frameIsCurrent = [](int64_t f) { return f <= 44; };
  const auto first = video::muxClip(task);
  CHECK(first.segmentsEncoded == 1);
  CHECK(first.segmentsLeft == 1);
  CHECK_FALSE(fs::exists(dir / "segments" / "00030.seg"));
  // The chunk beside finds every frame of the shared segment there once its own part is: it
  // encodes that segment, from the frames on disk, and its own.
  task.segmentsWithin = std::pair<int64_t, int64_t>{45, 74};  // 45-59 of 30-59, and segment 60-74
  task.frameIsCurrent = {};
  const auto second = video::muxClip(task);
  CHECK(second.segmentsEncoded == 2);
  CHECK(second.segmentsLeft == 0);
  for (const char* file : {"00000.seg", "00030.seg", "00060.seg"}) CHECK(fs::exists(dir / "segments" / file));
  CHECK_FALSE(fs::exists(whole.output));  // a task's share writes no MP4
  // Run again, a task keeps what it encoded, and what the chunk beside did.
  CHECK(video::muxClip(task).segmentsJoined == 2);
  // A frame of the shared segment that is not this clip's (another animation's, left in
  // frames/) keeps it from being encoded.
  fs::remove(dir / "segments" / "00030.seg");
  task.frameIsCurrent = [](int64_t f) { return f != 31; };
  CHECK(video::muxClip(task).segmentsLeft == 1);
  CHECK_FALSE(fs::exists(dir / "segments" / "00030.seg"));
  task.frameIsCurrent = {};
  CHECK(video::muxClip(task).segmentsEncoded == 1);

  video::MuxRequest join = whole;
  join.segmentsDir = task.segmentsDir;
  join.framesKey = task.framesKey;
  const auto joined = video::muxClip(join);
  CHECK(joined.segmentsJoined == 3);
  CHECK(joined.segmentsEncoded == 0);
  CHECK(readFile(join.output) == expected);


  // A segment of other frames is not joined: the mux encodes it again.
  video::MuxRequest other = join;
  other.framesKey = "frames of another animation";
  const auto encodedAgain = video::muxClip(other);
  CHECK(encodedAgain.segmentsJoined == 0);
  CHECK(encodedAgain.segmentsEncoded == 3);
  CHECK(readFile(join.output) == expected);

  // Nor is a segment cut short.
  const std::string bytes = readFile(dir / "segments" / "00060.seg");
  { std::ofstream(dir / "segments" / "00060.seg", std::ios::binary) << bytes.substr(0, bytes.size() - 40); }
  const auto damaged = video::muxClip(join);
  CHECK(damaged.segmentsJoined == 2);
  CHECK(damaged.segmentsEncoded == 1);
  CHECK(readFile(join.output) == expected);

  // Nor one that another libx264 build encoded: its key names the build, as libx264 names
  // itself in its stream, and another build may write other bytes.
  const std::string build = video::libx264Build();
  CHECK(std::regex_match(build, std::regex("x264 - core [0-9]+ r[0-9]+ [0-9a-f]+")));
  std::string segment = readFile(dir / "segments" / "00000.seg");
  const size_t named = segment.find(build);
  REQUIRE(named != std::string::npos);
  char& last = segment[named + build.size() - 1];
  last = last == '0' ? '1' : '0';
  { std::ofstream(dir / "segments" / "00000.seg", std::ios::binary) << segment; }
  const auto otherBuild = video::muxClip(join);
  CHECK(otherBuild.segmentsJoined == 1);
  CHECK(otherBuild.segmentsEncoded == 2);
  CHECK(readFile(join.output) == expected);
}

TEST_CASE("the writer refuses a segment out of place or of another stream") {
  const fs::path dir = test::scratchDir("video-segment-refused");
  video::VideoSettings vs;
  vs.width = 64, vs.height = 36;
  std::vector<uint8_t> grey(64 * 36 * 3, 128);
  auto segmentOf = [&](const video::VideoSettings& s, int frames) {
    video::SegmentEncoder e(s, "k");
    for (int i = 0; i < frames; ++i) e.addFrame(grey.data(), 64 * 3);
    return e.finish();
  };
  const auto segment = segmentOf(vs, 10);
  CHECK(segment.packets.size() == 10);
  CHECK(segment.packets.front().key);
  video::Mp4Writer writer(dir / "x.mp4", vs, {});
  CHECK_THROWS_WITH(writer.addVideoSegment(segment, 5), Catch::Contains("from frame 5 after 0 frames"));
  writer.addVideoSegment(segment, 0);
  video::VideoSettings smaller = vs;
  smaller.width = 32;
  std::vector<uint8_t> small(32 * 36 * 3, 128);
  video::SegmentEncoder e(smaller, "k");
  e.addFrame(small.data(), 32 * 3);
  CHECK_THROWS_WITH(writer.addVideoSegment(e.finish(), 10), Catch::Contains("other parameters"));
}
