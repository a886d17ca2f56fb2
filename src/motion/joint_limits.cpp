#include "motion/joint_limits.h"

#include <algorithm>
#include <cmath>

#include "figure/kinematics.h"

namespace animconv::motion {

// The figure's own convention, so that limits read as the figure model wrote them.
Vec3 eulerXYZDegrees(const Quat& q) { return figure::eulerXYZFromRotation(q); }

Quat fromEulerXYZDegrees(const Vec3& d) { return figure::rotationFromEulerXYZ(d); }

Quat clampToLimits(const JointLimits& limits, const Quat& q) {
  if (withinLimits(limits, q, 0)) return q;
  Vec3 e = eulerXYZDegrees(q);
  Vec3 c = glm::clamp(e, limits.min, limits.max);
  return fromEulerXYZDegrees(c);
}

bool withinLimits(const JointLimits& limits, const Quat& q, double tol) {
  Vec3 e = eulerXYZDegrees(q);
  for (int i = 0; i < 3; ++i)
    if (e[i] < limits.min[i] - tol || e[i] > limits.max[i] + tol) return false;
  return true;
}

void clampPose(const Skeleton& skeleton, Pose& pose) {
  for (int i = 0; i < skeleton.size(); ++i) {
    const auto& lim = skeleton.joint(i).limits;
    if (lim) pose.rotation[static_cast<size_t>(i)] = clampToLimits(*lim, pose.rotation[static_cast<size_t>(i)]);
  }
}

Quat twistAbout(const Quat& q, const Vec3& axis) {
  Vec3 v(q.x, q.y, q.z);
  Vec3 p = glm::dot(v, axis) * axis;
  Quat t(q.w, p.x, p.y, p.z);
  double n = glm::length(t);
  if (n < 1e-12) return Quat(1, 0, 0, 0);
  return t / n;
}

}  // namespace animconv::motion
