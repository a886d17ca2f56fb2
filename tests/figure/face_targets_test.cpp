// The face's morph targets do what their names say: visemes open, round and close the lips,
// the brow action units raise and lower the brows, AU45 closes the eyelids.
#include <algorithm>

#include <catch2/catch.hpp>

#include "figure/figure_model.h"
#include "gltf_reading.h"

using namespace animconv::figure;

namespace {

struct Offsets {
  std::vector<glm::vec3> rest, offset;
};

Offsets targetOf(const FigureModel& f, const std::string& joint, const std::string& material, const std::string& target) {
  const auto t = std::find(f.targetNames.begin(), f.targetNames.end(), target) - f.targetNames.begin();
  const tinygltf::Primitive& p = gltfread::primitiveOf(f.gltf, f.joint(joint).node, material);
  return {gltfread::readVec3(f.gltf, p.attributes.at("POSITION")), gltfread::readVec3(f.gltf, p.targets.at(size_t(t)).at("POSITION"))};
}

// The vertical gap between the lips along the mouth's centre line, at a weight of 1.
float mouthOpening(const FigureModel& f, const std::string& target) {
  const Offsets o = targetOf(f, "skullbase", "lips", target);
  // The primitive holds the upper lip's vertices, then as many of the lower lip's.
  const size_t half = o.rest.size() / 2;
  float upperLow = 1e9f, lowerHigh = -1e9f;
  for (size_t i = 0; i < o.rest.size(); ++i) {
    if (std::fabs(o.rest[i].x) > 0.004f) continue;
    const glm::vec3 p = o.rest[i] + o.offset[i];
    if (i < half) upperLow = std::min(upperLow, p.y);
    else lowerHigh = std::max(lowerHigh, p.y);
  }
  return upperLow - lowerHigh;
}

float mouthWidth(const FigureModel& f, const std::string& target) {
  const Offsets o = targetOf(f, "skullbase", "lips", target);
  float lo = 1e9f, hi = -1e9f;
  for (size_t i = 0; i < o.rest.size(); ++i) lo = std::min(lo, o.rest[i].x + o.offset[i].x), hi = std::max(hi, o.rest[i].x + o.offset[i].x);
  return hi - lo;
}

}  // namespace

TEST_CASE("visemes close, open and round the mouth") {
  const FigureModel f = loadFigureModel("models/jack-tall.glb");
  const float rest = mouthOpening(f, "viseme_X");
  CHECK(rest <= 0.0f);                                  // lips together at rest
  CHECK(mouthOpening(f, "viseme_A") <= rest);           // M B P pressed
  CHECK(mouthOpening(f, "viseme_B") > 0.001f);          // slightly open
  CHECK(mouthOpening(f, "viseme_C") > mouthOpening(f, "viseme_B"));
  CHECK(mouthOpening(f, "viseme_D") > 0.012f);          // wide open
  CHECK(mouthOpening(f, "viseme_D") > mouthOpening(f, "viseme_C"));
  CHECK(mouthOpening(f, "AU26") > mouthOpening(f, "AU25"));
  const float width = mouthWidth(f, "viseme_X");
  CHECK(mouthWidth(f, "viseme_E") < 0.85f * width);     // rounded
  CHECK(mouthWidth(f, "viseme_F") < mouthWidth(f, "viseme_E"));  // puckered
  CHECK(mouthWidth(f, "AU12") > 1.1f * width);          // the smile widens the mouth
  for (const glm::vec3& d : targetOf(f, "skullbase", "skin", "viseme_X").offset) REQUIRE(d == glm::vec3(0.0f));
}

TEST_CASE("the lip corners rise for AU12 and fall for AU15") {
  const FigureModel f = loadFigureModel("models/jack-stout.glb");
  auto cornerRise = [&](const std::string& t) {
    const Offsets o = targetOf(f, "skullbase", "lips", t);
    const auto corner = std::max_element(o.rest.begin(), o.rest.end(), [](auto a, auto b) { return a.x < b.x; }) - o.rest.begin();
    return o.offset[size_t(corner)].y;
  };
  CHECK(cornerRise("AU12") > 0.002f);
  CHECK(cornerRise("AU15") < -0.002f);
}

TEST_CASE("the brow action units raise the inner and outer brow and lower it") {
  const FigureModel f = loadFigureModel("models/jack-tall.glb");
  for (const char* side : {"l_eyebrow_joint", "r_eyebrow_joint"}) {
    auto lift = [&](const std::string& t, bool inner) {
      const Offsets o = targetOf(f, side, "brows", t);
      // The tube runs from the inner end (its first vertex, a pole) to the outer (its last).
      return inner ? o.offset.front().y : o.offset.back().y;
    };
    CHECK(lift("AU1", true) > 0.004f);
    CHECK(lift("AU1", true) > 2.0f * lift("AU1", false));
    CHECK(lift("AU2", false) > 0.004f);
    CHECK(lift("AU4", true) < -0.002f);
  }
}

TEST_CASE("AU45 closes the upper eyelids over the eye and nothing else") {
  const FigureModel f = loadFigureModel("models/jack-stout.glb");
  const Offsets lid = targetOf(f, "l_eyelid_joint", "skin", "AU45");
  float drop = 0.0f;
  for (const auto& d : lid.offset) drop = std::min(drop, d.y);
  CHECK(drop < -0.007f);  // the lid's edge comes down past the pupil
  for (const glm::vec3& d : targetOf(f, "skullbase", "lips", "AU45").offset) REQUIRE(d == glm::vec3(0.0f));
}
