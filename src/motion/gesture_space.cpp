#include "motion/gesture_space.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace animconv::motion {

const char* sideName(Side s) { return s == Side::Left ? "l" : "r"; }

namespace {

size_t wordIndex(const std::vector<std::string>& words, const std::string& w, const char* what) {
  auto it = std::find(words.begin(), words.end(), w);
  if (it == words.end()) throw Error(std::string("score: unknown ") + what + " '" + w + "'");
  return static_cast<size_t>(it - words.begin());
}

// An orthonormal frame whose columns are a, b, a x b.
glm::dmat3 frameOf(const Vec3& a, const Vec3& b) { return glm::dmat3(a, b, glm::cross(a, b)); }

}  // namespace

GestureSpace gestureSpaceFor(const Skeleton& sk, double scale) {
  const auto& pos = sk.restWorldPosition();
  const Measures& m = sk.measures();
  double shoulderY = pos[static_cast<size_t>(sk.index("l_shoulder"))].y;
  double hipY = pos[static_cast<size_t>(sk.index("l_hip"))].y;
  double torso = shoulderY - hipY;
  GestureSpace g;
  g.scale = scale;
  // head, shoulder, chest, abdomen, belt, lap: landmarks of the standing figure.
  g.heightY = {m.eyeHeight - 0.02, shoulderY - 0.02, shoulderY - 0.30 * torso, shoulderY - 0.62 * torso,
               shoulderY - 0.86 * torso, hipY - 0.06 * torso};
  g.chestY = g.heightY[2];
  // touching .. far: fractions of the arm's reach (shoulder to wrist) in front of the shoulders.
  const auto at = [&](const char* n) { return pos[static_cast<size_t>(sk.index(n))]; };
  const double reach = glm::length(at("l_elbow") - at("l_shoulder")) + glm::length(at("l_radiocarpal") - at("l_elbow"));
  g.forwardZ = {0.24 * reach, 0.38 * reach, 0.52 * reach, 0.68 * reach, 0.84 * reach};
  g.shoulder = {at("l_shoulder"), at("r_shoulder")};
  g.reach = reach;
  const double w = m.shoulderWidth;
  g.lateralX = {1.05 * w, 0.55 * w, 0.0, -0.55 * w, -1.05 * w};
  return g;
}

Vec3 wristGoal(const GestureSpace& g, const behavior::HandPose& p, Side side) {
  double y = g.heightY[wordIndex(behavior::kHeights, p.height, "height")];
  double z = g.forwardZ[wordIndex(behavior::kDistances, p.distance, "distance")];
  double x = g.lateralX[wordIndex(behavior::kLaterals, p.lateral, "lateral")];
  // Two hands at the centre keep a hand's breadth apart.
  x += sideSign(side) * 0.05;
  // Larger or smaller gesture space about its centre, just in front of the chest (§4.5).
  Vec3 centre(0, g.chestY, g.forwardZ[0]);
  Vec3 goal = centre + g.scale * (Vec3(x, y, z) - centre);
  // Low and high goals far forward lie beyond the arm: the gesture space is bounded by the
  // reach, so "far" at the lap is as far forward as the arm goes there.
  const Vec3& s = g.shoulder[side == Side::Left ? 0 : 1];
  const double r = 0.95 * g.reach;
  Vec3 d = goal - s;
  double side2 = d.x * d.x + d.y * d.y;
  if (glm::length(d) > r && side2 < r * r) goal.z = std::max(s.z + std::sqrt(r * r - side2), std::min(goal.z, s.z + 0.05));
  return goal;
}

Vec3 directionVector(const std::string& words, Side side) {
  Vec3 v(0);
  size_t start = 0;
  while (start <= words.size()) {
    size_t dash = words.find('-', start);
    std::string w = words.substr(start, dash == std::string::npos ? std::string::npos : dash - start);
    if (w == "forward") v += Vec3(0, 0, 1);
    else if (w == "back") v += Vec3(0, 0, -1);
    else if (w == "up") v += Vec3(0, 1, 0);
    else if (w == "down") v += Vec3(0, -1, 0);
    else if (w == "left") v += Vec3(1, 0, 0);
    else if (w == "right") v += Vec3(-1, 0, 0);
    else if (w == "in") v += Vec3(-sideSign(side), 0, 0);
    else if (w == "out") v += Vec3(sideSign(side), 0, 0);
    else throw Error("score: unknown direction '" + w + "' in '" + words + "'");
    if (dash == std::string::npos) break;
    start = dash + 1;
  }
  if (glm::length(v) < 1e-9) throw Error("score: direction '" + words + "' has no extent");
  return glm::normalize(v);
}

Quat handOrientation(const Vec3& fingersIn, const Vec3& palmIn, Side side) {
  Vec3 f = glm::normalize(fingersIn);
  Vec3 p = palmIn - glm::dot(palmIn, f) * f;
  if (glm::length(p) < 1e-6) {  // palm along the fingers: take the medial direction
    Vec3 m = restPalmDirection(side);
    p = m - glm::dot(m, f) * f;
    if (glm::length(p) < 1e-6) p = Vec3(0, 1, 0) - f.y * f;
  }
  p = glm::normalize(p);
  glm::dmat3 rest = frameOf(restFingerDirection(), restPalmDirection(side));
  glm::dmat3 goal = frameOf(f, p);
  return glm::normalize(glm::quat_cast(goal * glm::transpose(rest)));
}

}  // namespace animconv::motion
