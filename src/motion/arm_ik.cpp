#include "motion/arm_ik.h"

#include <algorithm>
#include <cmath>

#include "motion/skeleton.h"

namespace animconv::motion {

namespace {

glm::dmat3 frameOf(const Vec3& a, const Vec3& b) { return glm::dmat3(a, b, glm::cross(a, b)); }

Quat rotationBetweenFrames(const Vec3& a0, const Vec3& b0, const Vec3& a, const Vec3& b) {
  return glm::normalize(glm::quat_cast(frameOf(a, b) * glm::transpose(frameOf(a0, b0))));
}

// Local rotation (relative to rest) that gives joint `j` the world delta `delta` (world
// rotation = delta * rest world rotation) under a parent with world rotation `parent`.
Quat localForDelta(const Skeleton& sk, int j, const Quat& parent, const Quat& delta) {
  const Joint& jt = sk.joint(j);
  return glm::normalize(glm::inverse(parent * jt.restRotation) * delta * sk.restWorldRotation()[static_cast<size_t>(j)]);
}

Vec3 perpendicular(const Vec3& v, const Vec3& axis) {
  Vec3 p = v - glm::dot(v, axis) * axis;
  double n = glm::length(p);
  if (n < 1e-9) return glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
  return p / n;
}

double limitViolation(const Skeleton& sk, int j, const Quat& q) {
  const auto& lim = sk.joint(j).limits;
  if (!lim) return 0;
  Vec3 e = eulerXYZFromRotation(q);
  double v = 0;
  for (int i = 0; i < 3; ++i) v += std::max(0.0, lim->axis(i)[0] - e[i]) + std::max(0.0, e[i] - lim->axis(i)[1]);
  return v;
}

}  // namespace

ArmChain armChain(const Skeleton& sk, Side side) {
  std::string p = sideName(side);
  ArmChain a;
  a.side = side;
  a.clavicle = sk.index(p + "_sternoclavicular");
  a.shoulder = sk.index(p + "_shoulder");
  a.elbow = sk.index(p + "_elbow");
  a.wrist = sk.index(p + "_radiocarpal");
  const auto& pos = sk.restWorldPosition();
  a.upperLength = glm::length(pos[static_cast<size_t>(a.elbow)] - pos[static_cast<size_t>(a.shoulder)]);
  a.foreLength = glm::length(pos[static_cast<size_t>(a.wrist)] - pos[static_cast<size_t>(a.elbow)]);
  return a;
}

Mat4 parentWorld(const Skeleton& sk, const Pose& pose, int joint) {
  // The chain from the root to the parent only; the figure's joint lists are short.
  std::vector<int> chain;
  for (int j = sk.joint(joint).parent; j >= 0; j = sk.joint(j).parent) chain.push_back(j);
  Mat4 m(1.0);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Joint& jt = sk.joint(*it);
    Vec3 t = jt.parent < 0 ? pose.rootTranslation : jt.restTranslation;
    m = m * glm::translate(Mat4(1.0), t) * glm::mat4_cast(jt.restRotation * pose.rotations[static_cast<size_t>(*it)]);
  }
  return m;
}

ArmSolution solveArm(const Skeleton& sk, const ArmChain& arm, const Vec3& goal, Pose& pose) {
  ArmSolution sol;
  sol.wristGoal = goal;
  const auto& restPos = sk.restWorldPosition();
  auto at = [&](int j) { return restPos[static_cast<size_t>(j)]; };
  const Vec3 a0 = glm::normalize(at(arm.elbow) - at(arm.shoulder));   // upper arm at rest
  const Vec3 f0 = glm::normalize(at(arm.wrist) - at(arm.elbow));       // forearm at rest
  const Vec3 h0 = perpendicular(glm::cross(a0, Vec3(0, 0, 1)), a0);    // elbow hinge: flexion brings the forearm forward

  Mat4 sp = parentWorld(sk, pose, arm.shoulder);
  const Quat parentRot = rotationOf(sp);
  const Vec3 S = Vec3(sp * glm::dvec4(sk.joint(arm.shoulder).restTranslation, 1.0));
  const double L1 = arm.upperLength, L2 = arm.foreLength;

  Vec3 toGoal = goal - S;
  double dist = glm::length(toGoal);
  Vec3 u = dist > 1e-9 ? toGoal / dist : Vec3(0, -1, 0);
  double dMax = (L1 + L2) * 0.995, dMin = std::abs(L1 - L2) + 0.02;
  sol.withinReach = dist <= dMax;
  double d = std::clamp(dist, dMin, dMax);
  double along = (L1 * L1 - L2 * L2 + d * d) / (2 * d);
  double radius = std::sqrt(std::max(0.0, L1 * L1 - along * along));
  Vec3 centre = S + u * along;
  // Natural swivel: the elbow hangs down, a little out and back.
  Vec3 natural = perpendicular(Vec3(0.3 * sideSign(arm.side), -1.0, -0.25), u);
  Vec3 other = glm::cross(u, natural);

  auto solveFor = [&](double swivelDeg, Quat& qs, Quat& qe) {
    double phi = glm::radians(swivelDeg);
    Vec3 E = centre + radius * (std::cos(phi) * natural + std::sin(phi) * other);
    Vec3 W = S + u * d;
    Vec3 a = glm::normalize(E - S);
    Vec3 f = glm::normalize(W - E);
    Vec3 hinge = glm::cross(a, f);
    if (glm::length(hinge) < 1e-6) hinge = perpendicular(glm::cross(a, Vec3(0, 0, 1)), a);
    hinge = glm::normalize(hinge);
    // The upper arm's delta maps (a0, h0) to (a, hinge); the forearm bends about the hinge.
    Quat upper = rotationBetweenFrames(a0, h0, a, hinge);
    qs = localForDelta(sk, arm.shoulder, parentRot, upper);
    Quat shoulderWorld = parentRot * sk.joint(arm.shoulder).restRotation * qs;
    // The forearm's delta turns its rest direction f0 onto f: about the hinge.
    Quat foreDelta = glm::normalize(rotationBetween(upper * f0, f) * upper);
    qe = localForDelta(sk, arm.elbow, shoulderWorld, foreDelta);
  };

  // The natural swivel first, then growing departures until the limits are met.
  double best = 1e18, bestSwivel = 0;
  Quat bestS, bestE;
  for (int k = 0; k <= 18; ++k) {
    double sw = (k % 2 == 1 ? 1 : -1) * 10.0 * ((k + 1) / 2);
    Quat qs, qe;
    solveFor(sw, qs, qe);
    double v = limitViolation(sk, arm.shoulder, qs) + limitViolation(sk, arm.elbow, qe);
    if (v < best - 1e-9) {
      best = v, bestSwivel = sw, bestS = qs, bestE = qe;
    }
    if (v <= 0) break;
  }
  if (sk.joint(arm.shoulder).limits) bestS = clampToRange(*sk.joint(arm.shoulder).limits, bestS);
  if (sk.joint(arm.elbow).limits) bestE = clampToRange(*sk.joint(arm.elbow).limits, bestE);
  pose.rotations[static_cast<size_t>(arm.shoulder)] = bestS;
  pose.rotations[static_cast<size_t>(arm.elbow)] = bestE;
  sol.swivelDegrees = bestSwivel;
  Mat4 ep = parentWorld(sk, pose, arm.wrist);
  sol.wristReached = Vec3(ep * glm::dvec4(sk.joint(arm.wrist).restTranslation, 1.0));
  return sol;
}

void solveWrist(const Skeleton& sk, const ArmChain& arm, const Quat& handRotation, Pose& pose) {
  const auto& restPos = sk.restWorldPosition();
  const Vec3 f0 = glm::normalize(restPos[static_cast<size_t>(arm.wrist)] - restPos[static_cast<size_t>(arm.elbow)]);
  auto idx = [](int j) { return static_cast<size_t>(j); };

  // The forearm's pronation: the part of the hand's turn about the forearm axis that the
  // elbow's twist range allows moves to the forearm, the rest stays at the wrist.
  Mat4 wp = parentWorld(sk, pose, arm.wrist);
  Quat foreWorld = rotationOf(wp);
  Quat wristLocal = localForDelta(sk, arm.wrist, foreWorld, handRotation);
  Vec3 axisLocal = glm::normalize(glm::inverse(sk.restWorldRotation()[idx(arm.wrist)]) * f0);
  Quat twist = twistAbout(wristLocal, axisLocal);
  if (const auto& lim = sk.joint(arm.elbow).limits) {
    Quat elbow = pose.rotations[idx(arm.elbow)];
    // Apply the twist in the elbow's frame about the forearm's own axis.
    Vec3 axisElbow = glm::normalize(glm::inverse(sk.restWorldRotation()[idx(arm.elbow)]) * f0);
    double angle = 2 * std::atan2(glm::dot(Vec3(twist.x, twist.y, twist.z), axisLocal), twist.w);
    Quat candidate = glm::normalize(elbow * glm::angleAxis(angle, axisElbow));
    pose.rotations[idx(arm.elbow)] = clampToRange(*lim, candidate);
    wp = parentWorld(sk, pose, arm.wrist);
    foreWorld = rotationOf(wp);
    wristLocal = localForDelta(sk, arm.wrist, foreWorld, handRotation);
  }
  if (const auto& lim = sk.joint(arm.wrist).limits) wristLocal = clampToRange(*lim, wristLocal);
  pose.rotations[idx(arm.wrist)] = wristLocal;
}

}  // namespace animconv::motion
