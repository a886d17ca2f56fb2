#include "motion/skeleton.h"

#include <cmath>

namespace animconv::motion {

Quat rotationBetween(const Vec3& from, const Vec3& to) {
  double c = glm::dot(from, to);
  if (c < -0.999999) {  // opposite: half a turn about any perpendicular
    Vec3 axis = glm::cross(Vec3(1, 0, 0), from);
    if (glm::length(axis) < 1e-6) axis = glm::cross(Vec3(0, 1, 0), from);
    return glm::angleAxis(M_PI, glm::normalize(axis));
  }
  Vec3 axis = glm::cross(from, to);
  double s = std::sqrt((1 + c) * 2);
  return glm::normalize(Quat(0.5 * s, axis.x / s, axis.y / s, axis.z / s));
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
