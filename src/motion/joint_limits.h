#pragma once
// A joint's range of motion as Euler angles XYZ in degrees, the convention of the figure's
// node.extras.limits: rotation = Rx(x) * Ry(y) * Rz(z), each about the joint's local axes,
// relative to the rest rotation. Motion keeps every joint within its range (§4.5: "within
// the limits imposed by the arm's range of motion").
#include "motion/skeleton.h"

namespace animconv::motion {

Vec3 eulerXYZDegrees(const Quat& q);
Quat fromEulerXYZDegrees(const Vec3& degrees);

// The nearest rotation (per Euler angle) inside the limits.
Quat clampToLimits(const JointLimits& limits, const Quat& q);
bool withinLimits(const JointLimits& limits, const Quat& q, double toleranceDegrees = 0.01);

// Clamps every joint of a pose that has limits.
void clampPose(const Skeleton& skeleton, Pose& pose);

// Rotation of `q` about `axis` (unit): the twist of a swing-twist decomposition.
Quat twistAbout(const Quat& q, const Vec3& axis);

}  // namespace animconv::motion
