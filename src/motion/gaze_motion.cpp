#include "motion/gaze_motion.h"

#include <algorithm>
#include <cmath>

#include "motion/arm_ik.h"
#include "motion/skeleton.h"

namespace animconv::motion {

namespace {

// How the head's turn is shared down the neck (vc4) and at the skull (skullbase).
constexpr double kNeckShare = 0.35;
// The head turns this much of the way toward the gaze point; the eyes make up the rest
// (§4.8: the eyes follow the head).
constexpr double kHeadShare = 0.8;

}  // namespace

GazeMotion::GazeMotion(Vec3 eyeCentre, Vec3 initial, const MotionLimits& limits)
    : eye_(eyeCentre),
      path_(initial, limits.headAngularSpeed,
            [eyeCentre](const Vec3& a, const Vec3& b) {
              Vec3 u = glm::normalize(a - eyeCentre), v = glm::normalize(b - eyeCentre);
              return glm::degrees(std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0)));
            },
            [](const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }) {}

void GazeMotion::plan(const std::vector<behavior::GazeShift>& shifts, const std::vector<Vec3>& points) {
  std::vector<size_t> order(shifts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return shifts[a].start < shifts[b].start; });
  std::vector<Goal<Vec3>> goals;
  for (size_t i : order) {
    const auto& s = shifts[i];
    // The motion begins at the shift's start and has the specified duration (§4.10).
    goals.push_back({s.start, {}, true});
    goals.push_back({s.start + std::max(s.duration, 1e-3), points[i]});
  }
  path_.plan(goals, goals.empty() ? 0 : std::min(0.0, goals.front().time));
}

glm::dvec2 GazeMotion::headAngles(double t) const {
  Vec3 d = point(t) - eye_;
  double yaw = std::atan2(d.x, d.z);
  double pitch = std::atan2(-d.y, std::hypot(d.x, d.z));
  return glm::degrees(glm::dvec2(yaw, pitch)) * kHeadShare;
}

glm::dvec3 headMoveAngles(const std::vector<behavior::HeadMove>& moves, double t) {
  glm::dvec3 out(0);
  for (const auto& m : moves) {
    if (t < m.start || m.cycles <= 0 || m.angleDegrees == 0) continue;
    // One cycle goes down by the angle and back up at the angular velocity.
    double cycle = 2 * std::abs(m.angleDegrees) / std::max(1.0, m.angularVelocity);
    double total = cycle * m.cycles;
    if (m.end > m.start) total = std::min(total, m.end - m.start);
    double u = t - m.start;
    if (u >= total) continue;
    double phase = std::fmod(u, cycle) / cycle;
    double a = m.angleDegrees * std::pow(std::sin(M_PI * phase), 2);
    if (m.lexeme == "SHAKE") {
      int k = static_cast<int>(u / cycle);
      out.x += (k % 2 == 0 ? 1 : -1) * a;  // yaw, alternating sides
    } else if (m.lexeme == "TILT") {
      out.z += a;
    } else {
      out.y += a;                           // NOD: pitch down and back up
    }
  }
  return out;
}

Quat restAxesRotation(const Skeleton& sk, int j, const Quat& worldDelta) {
  const Quat& rw = sk.restWorldRotation()[static_cast<size_t>(j)];
  return glm::normalize(glm::inverse(rw) * worldDelta * rw);
}

void applyGaze(const Skeleton& sk, const glm::dvec3& head, const Vec3& point, Pose& pose) {
  auto rot = [](double yawDeg, double pitchDeg, double rollDeg) {
    return glm::angleAxis(glm::radians(yawDeg), Vec3(0, 1, 0)) * glm::angleAxis(glm::radians(pitchDeg), Vec3(1, 0, 0)) *
           glm::angleAxis(glm::radians(rollDeg), Vec3(0, 0, 1));
  };
  int neck = sk.find("vc4"), skull = sk.find("skullbase");
  if (neck >= 0)
    pose.rotations[static_cast<size_t>(neck)] =
        restAxesRotation(sk, neck, rot(head.x * kNeckShare, head.y * kNeckShare, head.z * kNeckShare));
  if (skull >= 0)
    pose.rotations[static_cast<size_t>(skull)] = restAxesRotation(
        sk, skull, rot(head.x * (1 - kNeckShare), head.y * (1 - kNeckShare), head.z * (1 - kNeckShare)));
  // The head within its range first, so that the eyes make up what it cannot turn.
  for (int j : {neck, skull})
    if (j >= 0 && sk.joint(j).limits)
      pose.rotations[static_cast<size_t>(j)] = clampToRange(*sk.joint(j).limits, pose.rotations[static_cast<size_t>(j)]);
  // Each eye turns from its rest direction (+z) onto the point.
  for (const char* name : {"l_eyeball_joint", "r_eyeball_joint"}) {
    int e = sk.find(name);
    if (e < 0) continue;
    Mat4 parent = parentWorld(sk, pose, e);
    Vec3 eyePos = Vec3(parent * glm::dvec4(sk.joint(e).restTranslation, 1.0));
    Quat parentRot = rotationOf(parent) * sk.joint(e).restRotation;
    Vec3 dirLocal = glm::normalize(glm::inverse(parentRot) * (point - eyePos));
    // Yaw and pitch only (the eye does not roll): Rx(pitch) * Ry(yaw) takes +z onto the point.
    double yaw = std::asin(std::clamp(dirLocal.x, -1.0, 1.0));
    double pitch = std::atan2(-dirLocal.y, dirLocal.z);
    Quat q = rotationFromEulerXYZ(glm::degrees(Vec3(pitch, yaw, 0)));
    if (const auto& lim = sk.joint(e).limits) q = clampToRange(*lim, q);
    pose.rotations[static_cast<size_t>(e)] = q;
  }
}

}  // namespace animconv::motion
