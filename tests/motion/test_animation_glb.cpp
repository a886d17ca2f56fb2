// animation.glb from a score built here for the bank scene: valid for the Khronos validator,
// the same bytes on every run, both figures placed and coloured, a key at every frame.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/atomic_file.h"
#include "core/time.h"
#include "motion/animate.h"
#include "motion/animation_glb.h"
#include "scene/scene.h"
#include "test_support.h"

using namespace animconv;

namespace {

behavior::Score bankScore(double duration) {
  behavior::Score s;
  s.scene = "bank";
  s.fps = 30;
  s.duration = duration;
  behavior::AgentScore gilbert, george;
  gilbert.agent = "Gilbert";
  george.agent = "George";
  behavior::Gesture g;
  g.id = "g-01", g.type = "iconic", g.conceptName = "check", g.hands = "both";
  g.phases = {0.1, 0.5, 0.6, 0.8, 1.0, 1.2, 1.7};
  behavior::HandPose left;
  left.height = "chest", left.distance = "forward", left.lateral = "left", left.handshape = "sketch";
  left.fingers = "forward", left.palm = "down";
  behavior::StrokeKey k0, k1;
  k0.at = 0, k0.left = left;
  k1.at = 1, k1.left = left;
  k1.left->lateral = "far-left";
  g.trajectory = {k0, k1};
  gilbert.gestures = {g};
  behavior::FacialAction brow;
  brow.au = "AU1", brow.start = 0.6, brow.attackPeak = 0.7, brow.relax = 0.9, brow.end = 1.0, brow.amount = 0.8;
  gilbert.face = {brow};
  for (int i = 0; i < 20; ++i) {
    behavior::LipKey k;
    k.time = 0.3 + i / 30.0, k.viseme = i % 2 ? "C" : "B";
    k.weights = {{k.viseme, 0.8}, {"X", 0.2}};
    gilbert.lips.push_back(k);
  }
  behavior::GazeShift away;
  away.start = 0.2, away.duration = 0.3, away.target = "away-left", away.point = {-0.6, 1.8, 1.5};
  gilbert.gaze = {away};
  behavior::HeadMove nod;
  nod.start = 1.0, nod.end = 1.6, nod.cycles = 2, nod.angleDegrees = 6, nod.angularVelocity = 50;
  nod.node = "back-channel";
  george.head = {nod};
  behavior::FacialAction blink;
  blink.au = "AU45", blink.start = 0.4, blink.attackPeak = 0.45, blink.relax = 0.5, blink.end = 0.6;
  george.face = {blink};
  s.agents = {gilbert, george};
  return s;
}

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
  behavior::Score score = bankScore(2.0);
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
  behavior::writeScore(dir / "score.json", bankScore(1.0));
  auto ok = test::runCommand(test::animconvBinary() + " animate scenes/bank.json --quiet --out " + dir.string());
  INFO(ok.output);
  CHECK(ok.exitCode == 0);
  CHECK(std::filesystem::file_size(dir / "animation.glb") > 10000);

  auto empty = test::scratchDir("motion-cli-missing");
  auto bad = test::runCommand(test::animconvBinary() + " animate scenes/bank.json --quiet --out " + empty.string());
  CHECK(bad.exitCode == 2);
  CHECK(!std::filesystem::exists(empty / "animation.glb"));
}
