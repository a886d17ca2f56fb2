// The shots as Embree renders them: the whole directed bank clip at a small size, where a cut
// shows as a jump in the mean absolute difference between consecutive frames, and frames
// around cuts rendered in chunks that cross shots or cut through one, which must give the
// same bytes.
#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <set>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bank_run.h"
#include "core/atomic_file.h"
#include "render/animation_clip.h"
#include "render/clip_frames.h"
#include "render/frame_key.h"
#include "render/render_animation.h"
#include "render/set_layer.h"
#include "scene/scene.h"

using namespace animconv;

namespace {

// The frame's pixels averaged over 4x4 blocks, 0..255: the per-frame sampling noise averages
// out, a change of camera does not.
std::vector<float> blocks(const std::filesystem::path& png) {
  OIIO::ImageBuf image(png.string());
  const OIIO::ImageBuf small = OIIO::ImageBufAlgo::resample(image, false, OIIO::ROI(0, image.spec().width / 4, 0, image.spec().height / 4, 0, 1, 0, 3));
  std::vector<float> px(static_cast<size_t>(small.spec().width * small.spec().height * 3));
  small.get_pixels(OIIO::ROI(0, small.spec().width, 0, small.spec().height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, px.data());
  for (float& v : px) v *= 255.0f;
  return px;
}

double meanAbsoluteDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

}  // namespace

TEST_CASE("cuts detected in the rendered frames fall exactly on shots.json's boundaries", "[direction][render]") {
  const auto& run = test::bankRun();
  const auto dir = test::copyOfDirectedBankRun("direction-cuts");
  const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 2", dir);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  std::vector<double> mad;
  std::vector<float> previous = blocks(render::framePath(dir / "frames", 0));
  for (int64_t f = 1; f < run.shots.frameCount; ++f) {
    std::vector<float> current = blocks(render::framePath(dir / "frames", f));
    mad.push_back(meanAbsoluteDifference(previous, current));
    previous = std::move(current);
  }
  std::vector<double> sorted = mad;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  // A cut: a jump well above what motion and noise give from one frame to the next.
  const double threshold = std::max(8.0 * median, 4.0);
  std::set<int64_t> detected, boundaries;
  for (size_t i = 0; i < mad.size(); ++i)
    if (mad[i] > threshold) detected.insert(static_cast<int64_t>(i) + 1);
  for (size_t i = 1; i < run.shots.shots.size(); ++i) boundaries.insert(run.shots.shots[i].first);
  double quietest = 1e9;
  for (int64_t b : boundaries) quietest = std::min(quietest, mad[static_cast<size_t>(b - 1)]);
  INFO("median difference " << median << ", threshold " << threshold << ", smallest at a cut " << quietest);
  CHECK(detected == boundaries);
  CHECK(boundaries.size() >= 6);
}

TEST_CASE("frames rendered in chunks that cross shots are the bytes of one render", "[direction][render]") {
  const auto& run = test::bankRun();
  REQUIRE(run.shots.shots.size() >= 3);
  const int64_t cut1 = run.shots.shots[1].first, cut2 = run.shots.shots[2].first;
  const int64_t first = cut1 - 2, last = cut1 + 2;
  const std::string one = fmt::format("{}:{}", first, last);
  std::vector<std::filesystem::path> dirs;
  // One render; chunks split at the cut; chunks split inside a shot; one chunk over two cuts.
  const std::vector<std::vector<std::string>> chunkings = {
      {one}, {fmt::format("{}:{}", first, cut1 - 1), fmt::format("{}:{}", cut1, last)},
      {fmt::format("{}:{}", first, cut1), fmt::format("{}:{}", cut1 + 1, last)},
      {fmt::format("{}:{}", first, cut2 + 1)}};
  for (size_t c = 0; c < chunkings.size(); ++c) {
    const auto dir = test::copyOfDirectedBankRun("direction-chunks-" + std::to_string(c));
    for (const auto& chunk : chunkings[c]) {
      const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 2 --frames " + chunk +
                                          (c == 2 ? " --threads 1" : ""),
                                      dir);
      INFO(r.output);
      REQUIRE(r.exitCode == 0);
    }
    dirs.push_back(dir);
  }
  for (int64_t f = first; f <= last; ++f)
    for (size_t c = 1; c < dirs.size(); ++c) {
      INFO("frame " << f << ", chunking " << c);
      CHECK(readFile(render::framePath(dirs[c] / "frames", f)) == readFile(render::framePath(dirs[0] / "frames", f)));
    }
}

TEST_CASE("a cut back to a camera setup reuses its still plate, with the bytes of a plate traced afresh", "[direction][render]") {
  const auto& run = test::bankRun();
  // The first shot whose camera an earlier shot had (direction/direct.h cameraSetups).
  size_t back = 0, before = 0;
  for (size_t i = 1; i < run.shots.shots.size() && back == 0; ++i)
    for (size_t j = 0; j < i; ++j) {
      const auto &a = run.shots.shots[i], &b = run.shots.shots[j];
      if (a.position == b.position && a.target == b.target && a.fovDegrees == b.fovDegrees && j + 1 < i) {
        back = i, before = j;
        break;
      }
    }
  REQUIRE(back > 0);
  const int64_t first = run.shots.shots[before].last, last = run.shots.shots[back].first + 1;
  const auto whole = test::copyOfDirectedBankRun("direction-plate-whole");
  const auto alone = test::copyOfDirectedBankRun("direction-plate-alone");
  const auto r = test::animconvIn(fmt::format("render scenes/bank.json --quiet --resolution 96x54 --spp 2 --frames {}:{} --report '{}'",
                                              first, last, (whole / "report.json").string()),
                                  whole);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(readFile(whole / "report.json")).at("stillPlatesReused").get<int>() >= 1);
  const auto a = test::animconvIn(fmt::format("render scenes/bank.json --quiet --resolution 96x54 --spp 2 --frames {}:{}",
                                              last - 1, last),
                                  alone);
  INFO(a.output);
  REQUIRE(a.exitCode == 0);
  for (int64_t f = last - 1; f <= last; ++f) {
    INFO("frame " << f << " of the " << run.shots.shots[back].kind << " shot that cuts back to shot " << before);
    CHECK(readFile(render::framePath(alone / "frames", f)) == readFile(render::framePath(whole / "frames", f)));
  }
}

TEST_CASE("a chunk that cuts through a shot gives the bytes of the shot drawn whole, whatever the layers' budget",
          "[direction][render]") {
  const auto& run = test::bankRun();
  // The longest shot, and three frames in its middle.
  const direction::Shot& shot = *std::max_element(run.shots.shots.begin(), run.shots.shots.end(),
                                                  [](const auto& x, const auto& y) { return x.frames() < y.frames(); });
  REQUIRE(shot.frames() >= 30);
  const int64_t a = (shot.first + shot.last) / 2 - 1, b = a + 2;
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  const render::AnimationClip clip = render::AnimationClip::load(run.dir / "animation.glb");
  const render::FrameSettings s = render::frameSettingsFor(scene, 96, 54, 2);
  const size_t fixedBytes = render::SetLayer::fixedBytesFor(s);
  // The shot drawn whole, through one layer for all its frames.
  std::vector<std::vector<float>> reference;  // frames a..b
  size_t shotRecords = 0;
  {
    render::ClipFrames whole(scene, clip, run.shots, s, shot.first, shot.last);
    for (int64_t f = shot.first; f <= shot.last; ++f) {
      render::Image image = whole.render(f);
      if (f >= a && f <= b) reference.push_back(std::move(image.rgb));
    }
    REQUIRE(whole.layersBuilt() == 1);
    shotRecords = whole.layer()->bytes() - fixedBytes;
  }
  size_t chunkRecords = 0;
  {
    render::ClipFrames alone(scene, clip, run.shots, s, a, b);
    alone.render(a);
    REQUIRE(alone.layer());
    chunkRecords = alone.layer()->bytes() - fixedBytes;
  }
  INFO("records: " << shotRecords << " bytes for the shot, " << chunkRecords << " for the three frames");
  REQUIRE(chunkRecords < shotRecords);
  // A budget that the three frames' records fit and the whole shot's do not: the shot's
  // layers are halved into shorter spans, which must not change a byte of these frames,
  // whether the shot is drawn whole, as a farm task draws a chunk (its layers made for the
  // frames up to the clip's end), or as the chunk alone.
  const size_t budget = fixedBytes + (chunkRecords + shotRecords) / 2;
  render::ClipFrames squeezed(scene, clip, run.shots, s, shot.first, shot.last, true, budget);
  render::ClipFrames task(scene, clip, run.shots, s, a, run.shots.frameCount - 1, true, budget);
  render::ClipFrames chunk(scene, clip, run.shots, s, a, b, true, budget);
  for (int64_t f = shot.first; f <= shot.last; ++f) {
    const render::Image image = squeezed.render(f);
    if (f < a || f > b) continue;
    INFO("frame " << f);
    const auto& expected = reference[static_cast<size_t>(f - a)];
    CHECK(image.rgb == expected);
    CHECK(task.render(f).rgb == expected);
    CHECK(chunk.render(f).rgb == expected);
  }
  CHECK(squeezed.layersBuilt() > 1);  // the whole shot did not fit, shorter spans did
  CHECK(chunk.layer() != nullptr);
}

TEST_CASE("a frame is rendered again when its shot's camera changes", "[direction][render]") {
  const auto& run = test::bankRun();
  const auto dir = test::copyOfDirectedBankRun("direction-reshoot");
  const int64_t f = run.shots.shots[1].first;
  const std::string frames = fmt::format(" --frames {}:{}", f, f + 1);
  REQUIRE(test::animconvIn("render scenes/bank.json --quiet --resolution 64x36 --spp 1" + frames, dir).exitCode == 0);
  const std::string before = readFile(render::framePath(dir / "frames", f));
  // The fixed two-shot for the same animation: frame f changes camera, so it is drawn again.
  REQUIRE(test::animconvIn("direct scenes/bank.json --quiet --camera fixed", dir).exitCode == 0);
  const auto r = test::animconvIn("render scenes/bank.json --resolution 64x36 --spp 1" + frames, dir);
  INFO(r.output);
  CHECK(r.output.find("2 frames rendered, 0 already done") != std::string::npos);
  CHECK(readFile(render::framePath(dir / "frames", f)) != before);
}
