#pragma once
// The figure's kinematics as motion drives it: figure/kinematics.h's Joint, Pose, ranges of
// motion and Skeleton (forward kinematics), under the names motion uses, and the rotation
// arithmetic of its rules.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "figure/kinematics.h"

namespace animconv::motion {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;
using Mat4 = glm::dmat4;

using figure::clampToRange;
using figure::eulerXYZFromRotation;
using figure::Joint;
using figure::Measures;
using figure::Pose;
using figure::RangeOfMotion;
using figure::rotationFromEulerXYZ;
using figure::Skeleton;
using figure::withinRange;

inline Vec3 positionOf(const Mat4& m) { return Vec3(m[3]); }
inline Quat rotationOf(const Mat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }
// The shortest rotation taking unit vector `from` onto unit vector `to`.
Quat rotationBetween(const Vec3& from, const Vec3& to);
// Rotation of `q` about `axis` (unit): the twist of a swing-twist decomposition.
Quat twistAbout(const Quat& q, const Vec3& axis);

}  // namespace animconv::motion
