// The golden frames of the bank scene (golden/frames.json lists them; scripts/regenerate-goldens
// makes them): the whole pipeline up to animation.glb runs, then `animconv direct` twice: with
// the scene's own direction (auto) and with the fixed two-shot (`--camera fixed`). The listed
// frames render at the goldens' size with the camera each names and are compared with
// OpenImageIO's ImageBufAlgo::compare using the thresholds of OpenImageIO's own test suite; a
// failing frame leaves a diff image beside it. A frame of the directed clip must lie in a shot
// of the kind it is listed for (an over-the-shoulder shot, a closer shot).
#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "direction/shots.h"
#include "render/render_animation.h"
#include "scene/scene.h"
#include "test_support.h"

using namespace animconv;

namespace {

// OpenImageIO's testsuite defaults (testsuite/runtest.py): a pixel fails above 0.004, at most
// 0.02 % of the pixels may fail, and none may differ by more than 0.012.
constexpr float kFailThreshold = 0.004f;
constexpr double kFailPercent = 0.02;
constexpr float kHardFail = 0.012f;

struct GoldenFrame {
  std::string name, file, what, camera, shot;
  int64_t frame = 0;
};

}  // namespace

TEST_CASE("the bank scene's golden frames render as stored in golden/", "[render][golden]") {
  std::ifstream in("golden/frames.json");
  if (!in.good()) FAIL("golden/frames.json is missing: run scripts/regenerate-goldens");
  const nlohmann::json index = nlohmann::json::parse(in);
  const auto dir = test::scratchDir("render-golden");
  const std::string bin = test::animconvBinary();
  const std::string scenePath = index.at("scene").get<std::string>();
  for (const char* stage : {"plan", "say", "speak", "behave", "animate"}) {
    const auto r = test::runCommand(bin + " " + stage + " " + scenePath + " --quiet --out " + dir.string());
    INFO(stage << ": " << r.output);
    REQUIRE(r.exitCode == 0);
  }
  // The fixed camera's run folder shares the stages up to animation.glb.
  const auto fixedDir = dir / "fixed";
  std::filesystem::create_directories(fixedDir);
  for (const char* file : {"speech.json", "score.json", "animation.glb"})
    std::filesystem::copy_file(dir / file, fixedDir / file);
  for (const auto& [out, camera] : {std::pair{dir, "auto"}, std::pair{fixedDir, "fixed"}}) {
    const auto r = test::runCommand(bin + " direct " + scenePath + " --quiet --camera " + camera + " --out " + out.string());
    INFO("direct --camera " << camera << ": " << r.output);
    REQUIRE(r.exitCode == 0);
  }
  const scene::Scene scene = scene::loadScene(scenePath);
  render::RenderJob job;
  job.scene = &scene;
  job.width = index.at("resolution").at(0).get<int>();
  job.height = index.at("resolution").at(1).get<int>();
  job.spp = index.at("spp").get<int>();
  job.quiet = true;
  REQUIRE(index.at("frames").size() >= 5);
  for (const auto& f : index.at("frames")) {
    GoldenFrame g{f.at("name"), f.at("file"), f.value("what", ""), f.at("camera"), f.value("shot", ""),
                  f.at("frame").get<int64_t>()};
    const auto run = g.camera == "fixed" ? fixedDir : dir;
    job.animation = run / "animation.glb";
    job.shots = run / "shots.json";
    job.framesDir = run / "frames";
    if (!g.shot.empty()) {
      const direction::ShotList shots = direction::readShots(job.shots);
      INFO(g.name << ": frame " << g.frame << " is in a " << shots.at(g.frame).kind << " shot");
      CHECK(shots.at(g.frame).kind == g.shot);
    }
    job.frames = {{g.frame, g.frame}};
    render::renderAnimation(job);
    const auto rendered = render::framePath(job.framesDir, g.frame);
    OIIO::ImageBuf result(rendered.string()), golden(("golden/" + g.file));
    REQUIRE(golden.init_spec(golden.name(), 0, 0));
    const auto cmp = OIIO::ImageBufAlgo::compare(result, golden, kFailThreshold, kFailThreshold);
    const double pixels = static_cast<double>(golden.spec().width) * golden.spec().height;
    const bool pass = !cmp.error && cmp.maxerror <= kHardFail && 100.0 * static_cast<double>(cmp.nfail) / pixels <= kFailPercent;
    if (!pass) {
      OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(result, golden);
      diff = OIIO::ImageBufAlgo::mul(diff, 8.0f);
      diff.write((dir / ("diff-" + g.file)).string());
    }
    INFO(g.name << " (" << g.what << "), frame " << g.frame << ": max error " << cmp.maxerror << ", "
                << cmp.nfail << " pixels over " << kFailThreshold << "; rendered " << rendered.string()
                << ", diff " << (dir / ("diff-" + g.file)).string());
    CHECK(pass);
  }
}
