#include "motion/agent_motion.h"

#include <cmath>

#include "motion/skeleton.h"

namespace animconv::motion {

namespace {

// The relaxed hand at rest hangs a little in front of the thigh, the elbow slightly bent.
const Vec3 kRestWristOffset(0, 0.006, 0.05);
// A beat dips the wrist this far (metres, scaled by the gesture space).
constexpr double kBeatDip = 0.035;

Quat yawRotation(double deg) { return glm::angleAxis(glm::radians(deg), Vec3(0, 1, 0)); }

}  // namespace

Vec3 Placement::toFigure(const Vec3& world) const { return glm::inverse(yawRotation(yawDegrees)) * (world - position); }
Vec3 Placement::toWorld(const Vec3& figure) const { return position + yawRotation(yawDegrees) * figure; }

double facingYawDegrees(const Vec3& from, const Vec3& to) {
  Vec3 d = to - from;
  if (std::hypot(d.x, d.z) < 1e-9) return 0;
  return glm::degrees(std::atan2(d.x, d.z));
}

Vec3 eyeCentre(const Skeleton& sk) {
  int l = sk.find("l_eyeball_joint"), r = sk.find("r_eyeball_joint");
  const auto& pos = sk.restWorldPosition();
  if (l >= 0 && r >= 0) return 0.5 * (pos[static_cast<size_t>(l)] + pos[static_cast<size_t>(r)]);
  return Vec3(0, sk.measures().eyeHeight, 0.08);
}

AgentMotion::AgentMotion(AgentSetup setup) : setup_(std::move(setup)) {
  const Skeleton& sk = *setup_.skeleton;
  space_ = gestureSpaceFor(sk, setup_.gestureSpace, setup_.gestureScale);
  leftArm_ = armChain(sk, Side::Left);
  rightArm_ = armChain(sk, Side::Right);
  leftRest_ = restFor(leftArm_);
  rightRest_ = restFor(rightArm_);
  left_ = std::make_unique<HandMotion>(Side::Left, leftRest_, *setup_.handshapes, setup_.limits);
  right_ = std::make_unique<HandMotion>(Side::Right, rightRest_, *setup_.handshapes, setup_.limits);
  left_->plan(setup_.score->gestures, space_);
  right_->plan(setup_.score->gestures, space_);

  Vec3 eye = eyeCentre(sk);
  gaze_ = std::make_unique<GazeMotion>(eye, setup_.placement.toFigure(setup_.otherEyes), setup_.limits);
  std::vector<Vec3> points;
  for (const auto& g : setup_.score->gaze) {
    Vec3 p(g.point[0], g.point[1], g.point[2]);
    // "other" without a point: the other agent's eyes.
    if (g.point == std::array<double, 3>{0, 0, 0} && g.target == "other") p = setup_.otherEyes;
    points.push_back(setup_.placement.toFigure(p));
  }
  gaze_->plan(setup_.score->gaze, points);
  face_ = std::make_unique<FaceMotion>(*setup_.score, setup_.jawDegrees);
  breathing_.phase = setup_.breathingPhase;
}

HandRest AgentMotion::restFor(const ArmChain& arm) const {
  const Skeleton& sk = *setup_.skeleton;
  HandRest r;
  Vec3 restWrist = sk.restWorldPosition()[static_cast<size_t>(arm.wrist)];
  r.wrist = restWrist + Vec3(sideSign(arm.side) * 0.01, kRestWristOffset.y, kRestWristOffset.z);
  // The hand continues the forearm's line at rest.
  Pose p = sk.restPose();
  solveArm(sk, arm, r.wrist, p);
  auto world = sk.forward(p);
  Vec3 fore = glm::normalize(positionOf(world[static_cast<size_t>(arm.wrist)]) - positionOf(world[static_cast<size_t>(arm.elbow)]));
  r.orientation = rotationBetween(restFingerDirection(), fore);
  return r;
}

Vec3 AgentMotion::wristTarget(Side side, double t) const {
  const HandMotion& h = hand(side);
  return h.wrist(t) - Vec3(0, kBeatDip * setup_.gestureScale * h.beat(t), 0);
}

void AgentMotion::applyArm(const HandMotion& h, const ArmChain& arm, double t, Pose& pose) const {
  const Skeleton& sk = *setup_.skeleton;
  solveArm(sk, arm, wristTarget(h.side(), t), pose);
  Quat o = h.orientation(t);
  // The beat's wrist flick: the fingers dip with the hand.
  double b = h.beat(t);
  if (b > 0) {
    Vec3 fingers = o * restFingerDirection();
    Vec3 axis = glm::cross(fingers, Vec3(0, -1, 0));
    if (glm::length(axis) > 1e-6)
      o = glm::angleAxis(glm::radians(setup_.limits.beatAmplitudeDegrees * b), glm::normalize(axis)) * o;
  }
  solveWrist(sk, arm, o, pose);
  applyHandshape(sk, h.side(), h.shape(t), pose);
}

AgentFrame AgentMotion::at(double t) const {
  const Skeleton& sk = *setup_.skeleton;
  AgentFrame f;
  f.pose = sk.restPose();
  breathing_.apply(sk, t, f.pose);
  glm::dvec2 gazeAngles = gaze_->headAngles(t);
  glm::dvec3 move = headMoveAngles(setup_.score->head, t);
  glm::dvec3 head(gazeAngles.x + move.x, gazeAngles.y + move.y, move.z);
  applyGaze(sk, head, gaze_->point(t), f.pose);
  applyArm(*left_, leftArm_, t, f.pose);
  applyArm(*right_, rightArm_, t, f.pose);
  f.weights = face_->weights(t);
  face_->applyJoints(sk, f.weights, f.pose);
  sk.clampToRanges(f.pose);
  return f;
}

}  // namespace animconv::motion
