#include "motion/gesture_space.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace animconv::motion {

const char* sideName(Side s) { return s == Side::Left ? "l" : "r"; }

namespace {

// An orthonormal frame whose columns are a, b, a x b.
glm::dmat3 frameOf(const Vec3& a, const Vec3& b) { return glm::dmat3(a, b, glm::cross(a, b)); }

}  // namespace

FigureGestureSpace gestureSpaceFor(const Skeleton& sk, const behavior::GestureSpace& space, double scale) {
  const auto at = [&](const char* n) { return sk.restWorldPosition()[static_cast<size_t>(sk.index(n))]; };
  const Vec3 l = at("l_shoulder"), r = at("r_shoulder");
  const double torso = l.y - at("l_hip").y;
  FigureGestureSpace g;
  g.space = space;
  g.scale = scale;
  g.origin = Vec3(0, l.y - 0.30 * torso, 0.5 * (l.z + r.z));
  g.shoulder = {l, r};
  g.reach = glm::length(at("l_elbow") - l) + glm::length(at("l_radiocarpal") - at("l_elbow"));
  return g;
}

Vec3 wristGoal(const FigureGestureSpace& g, const behavior::HandPose& p, Side side) {
  Vec3 goal = g.origin + g.space.offset(p, side == Side::Left, g.scale);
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
