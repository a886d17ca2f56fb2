// Handshapes (§4.5 "an extensible library of hand shape primitives ... varying degrees of
// relaxation towards a neutral hand position. The speed at which the hand may change shape is
// also limited") and the limits file behave and animate share.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.h"
#include "motion_rig.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::motion;
using namespace animconv::motion::test;

TEST_CASE("handshapes change under a speed limit and relax to neutral") {
  Rig rig;
  HandshapeLibrary& lib = rig.shapes;
  for (const char* name : {"flat", "fist", "point", "cupped", "spread", "jaw", "pen", "sketch", "relaxed"})
    CHECK(lib.has(name));
  auto half = lib.relaxed("fist", 0.5);
  CHECK(half[2][0] == Approx(0.5 * (lib.shape("fist")[2][0] + lib.neutral()[2][0])));

  rig.score.gestures = {gesture("g-1", 0.5, 0.05, pose("chest", "forward", "right", "fist"))};
  AgentMotion m = rig.motion();
  const auto& ph = rig.score.gestures[0].phases;
  // 50 ms is too little to close the hand: part way at the stroke's start, closed later.
  double early = largestDifference(m.hand(Side::Right).shape(ph.ready), lib.shape("fist"));
  CHECK(early > 20);
  CHECK(largestDifference(m.hand(Side::Right).shape(ph.stroke + 0.1), lib.shape("fist")) < 1);
  CHECK(largestDifference(m.hand(Side::Right).shape(ph.end + 0.1), lib.neutral()) < 1e-6);
}

TEST_CASE("the hold relaxes a handshape toward neutral by the degree the library gives") {
  Rig rig;
  const HandshapeLibrary& lib = rig.shapes;
  CHECK(lib.relaxation("fist").stroke == 0);
  CHECK(lib.relaxation("fist").hold == Approx(0.35));
  CHECK(lib.relaxation("pen").hold == 0);  // a pen held for writing stays held
  for (const char* name : {"fist", "pen"}) {
    INFO(name);
    rig.score.gestures = {gesture("g-1", 0.5, 0.5, pose("chest", "forward", "right", name))};
    AgentMotion m = rig.motion();
    const auto& ph = rig.score.gestures[0].phases;
    CHECK(largestDifference(m.hand(Side::Right).shape(ph.strokeEnd), lib.shape(name)) < 1e-6);
    CHECK(largestDifference(m.hand(Side::Right).shape(ph.relax), lib.relaxed(name, lib.relaxation(name).hold)) < 1e-6);
  }
  CHECK(largestDifference(lib.relaxed("fist", 0.35), lib.shape("fist")) > 20);
}

TEST_CASE("a shape's own degrees of relaxation override the library's, and bad degrees are located errors") {
  auto dir = animconv::test::scratchDir("motion-relaxation");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::string others = R"("thumb": {}, "middle": {}, "ring": {}, "little": {})";
  const std::string shapes = R"("shapes": {"relaxed": {"index": {"mcp": 10}, )" + others + R"(}, "fist": {"index": {"mcp": 90}, )" +
                             others + R"(}, "tense": {"relaxation": {"stroke": 0.5}, "index": {"mcp": 90}, )" + others + "}}";
  auto lib = HandshapeLibrary::load(write("ok.json", "{\"relaxation\": {\"stroke\": 0, \"hold\": 0.25}, " + shapes + "}"));
  CHECK(lib.relaxation("fist").hold == Approx(0.25));
  CHECK(lib.relaxation("tense").stroke == Approx(0.5));
  CHECK(lib.relaxation("tense").hold == Approx(0.25));  // unnamed phases keep the library's degree

  Rig rig;
  rig.shapes = lib;
  rig.score.gestures = {gesture("g-1", 0.5, 0.5, pose("chest", "forward", "right", "tense"))};
  AgentMotion m = rig.motion();
  const auto& ph = rig.score.gestures[0].phases;
  CHECK(m.hand(Side::Right).shape(ph.stroke)[1][0] == Approx(50));
  CHECK(m.hand(Side::Right).shape(ph.relax)[1][0] == Approx(90 - 0.25 * 80));

  try {
    HandshapeLibrary::load(write("bad.json", "{\"relaxation\": {\"hold\": 1.5}, " + shapes + "}"));
    FAIL("a degree of relaxation above 1 was accepted");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK(e.jsonPath() == "relaxation.hold");
  }
}

TEST_CASE("motion-limits.json is read once for behave and animate: a misspelt field is a located error") {
  const MotionLimits m = loadMotionLimits("models/motion-limits.json");
  CHECK(m.handSpeed == Approx(1.5));
  CHECK(m.restSpeed > m.handSpeed);
  CHECK(m.minRelaxation <= m.relaxation);
  auto dir = animconv::test::scratchDir("motion-limits");
  std::ofstream(dir / "typo.json") << "{\"handSpeed\": 1.5,\n \"headAngularSped\": 250}";
  try {
    loadMotionLimits(dir / "typo.json");
    FAIL("an unknown field was accepted");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK(e.loc().line == 2);
    CHECK(std::string(e.what()).find("headAngularSped") != std::string::npos);
  }
}

