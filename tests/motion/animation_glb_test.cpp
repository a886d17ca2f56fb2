// animation.glb from a score built here for the bank scene: valid for the Khronos validator,
// the same bytes on every run, both figures placed and coloured, a key at every frame.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/atomic_file.h"
#include "core/time.h"
#include "motion/animate.h"
#include "motion/animation_glb.h"
#include "scene/scene.h"
#include "synthetic_score.h"
#include "test_support.h"

using namespace animconv;

namespace {

tinygltf::Model parse(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                      static_cast<unsigned>(bytes.size())));
  return m;
}

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST_CASE("animation.glb holds both figures with a key at every frame and passes the validator") {
  scene::Scene scene = scene::loadScene("scenes/bank.json");
  behavior::Score score = motion::test::bankScore(2.0);
  motion::AnimateResult r = motion::animate(scene, score, {true});
  const int64_t frames = frameCount(2.0, scene.render.fps);
  CHECK(r.frameCount == frames);

  SECTION("the same score gives the same bytes") { CHECK(motion::animate(scene, score, {true}).glb == r.glb); }

  SECTION("the Khronos validator finds no errors") {
    auto dir = test::scratchDir("motion-glb");
    writeFileAtomic(dir / "animation.glb", r.glb);
    auto v = test::runCommand("node scripts/node/validate-gltf.js " + (dir / "animation.glb").string());
    INFO(v.output);
    CHECK(v.exitCode == 0);
  }

  SECTION("asset extras, placement, colours and channels follow the contract") {
    tinygltf::Model m = parse(r.glb);
    const auto& extras = m.asset.extras;
    CHECK(extras.Get("fps").GetNumberAsDouble() == Approx(30));
    CHECK(extras.Get("frameCount").GetNumberAsInt() == frames);
    CHECK(extras.Get("duration").GetNumberAsDouble() == Approx(2.0));
    CHECK(extras.Get("scene").Get<std::string>() == "bank");
    CHECK(extras.Get("hash").Get<std::string>() == motion::animationHash(r.glb));
    CHECK(extras.Get("hash").Get<std::string>() == r.hash);

    int gilbert = nodeNamed(m, "Gilbert");
    REQUIRE(gilbert >= 0);
    CHECK(nodeNamed(m, "George") >= 0);
    CHECK(nodeNamed(m, "Gilbert/humanoid_root") >= 0);
    CHECK(nodeNamed(m, "George/r_carpal_distal_interphalangeal_5") >= 0);
    // Gilbert at x = -0.6 faces George at x = +0.6: a quarter turn about y.
    const auto& top = m.nodes[static_cast<size_t>(gilbert)];
    CHECK(top.translation[0] == Approx(-0.6));
    CHECK(top.rotation[1] == Approx(std::sin(M_PI / 4)));
    bool shirtColoured = false;
    for (const auto& mat : m.materials)
      if (mat.name == "shirt" && std::abs(mat.pbrMetallicRoughness.baseColorFactor[0] - 0.20) < 1e-6) shirtColoured = true;
    CHECK(shirtColoured);

    REQUIRE(m.animations.size() == 1);
    const auto& anim = m.animations[0];
    CHECK(anim.name == "conversation");
    int weights = 0, translations = 0;
    for (const auto& c : anim.channels) {
      const auto& s = anim.samplers[static_cast<size_t>(c.sampler)];
      CHECK(s.interpolation == "LINEAR");
      const auto& input = m.accessors[static_cast<size_t>(s.input)];
      CHECK(static_cast<int64_t>(input.count) == frames);
      CHECK(input.maxValues[0] == Approx(frameTime(frames - 1, 30)).epsilon(1e-6));
      weights += c.target_path == "weights";
      translations += c.target_path == "translation";
    }
    CHECK(weights >= 2);
    CHECK(translations == 2);
  }
}

TEST_CASE("animconv animate writes animation.glb from score.json and rejects a missing score") {
  auto dir = test::scratchDir("motion-cli");
  behavior::writeScore(dir / "score.json", motion::test::bankScore(1.0));
  auto ok = test::runCommand(test::animconvBinary() + " animate scenes/bank.json --quiet --out " + dir.string());
  INFO(ok.output);
  CHECK(ok.exitCode == 0);
  CHECK(std::filesystem::file_size(dir / "animation.glb") > 10000);

  auto empty = test::scratchDir("motion-cli-missing");
  auto bad = test::runCommand(test::animconvBinary() + " animate scenes/bank.json --quiet --out " + empty.string());
  CHECK(bad.exitCode == 2);
  CHECK(!std::filesystem::exists(empty / "animation.glb"));
}
