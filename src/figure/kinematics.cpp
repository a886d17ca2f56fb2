#include "figure/kinematics.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.h"

namespace animconv::figure {

bool RangeOfMotion::contains(const glm::dvec3& e, double slack) const {
  return e.x >= x[0] - slack && e.x <= x[1] + slack && e.y >= y[0] - slack && e.y <= y[1] + slack &&
         e.z >= z[0] - slack && e.z <= z[1] + slack;
}

glm::dvec3 RangeOfMotion::clamp(const glm::dvec3& e) const {
  return {std::clamp(e.x, x[0], x[1]), std::clamp(e.y, y[0], y[1]), std::clamp(e.z, z[0], z[1])};
}

RangeOfMotion mirrored(const RangeOfMotion& r) { return {r.x, {-r.y[1], -r.y[0]}, {-r.z[1], -r.z[0]}}; }

Skeleton::Skeleton(std::vector<Joint> joints, Measures measures) : joints_(std::move(joints)), measures_(measures) {
  restWorld_.resize(joints_.size());
  restPosition_.resize(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    if (j.parent >= static_cast<int>(i)) throw Error("skeleton: joint '" + j.name + "' comes before its parent");
    if (j.parent < 0) {
      restWorld_[i] = j.restRotation;
      restPosition_[i] = j.restTranslation;
    } else {
      const auto p = static_cast<size_t>(j.parent);
      restWorld_[i] = restWorld_[p] * j.restRotation;
      restPosition_[i] = restPosition_[p] + restWorld_[p] * j.restTranslation;
    }
  }
}

int Skeleton::find(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::index(const std::string& name) const {
  const int i = find(name);
  if (i < 0) throw Error("figure has no joint '" + name + "'");
  return i;
}

Pose Skeleton::restPose() const {
  Pose p;
  p.rotations.assign(joints_.size(), glm::dquat(1.0, 0.0, 0.0, 0.0));
  if (!joints_.empty()) p.rootTranslation = joints_[0].restTranslation;
  return p;
}

std::vector<glm::dmat4> Skeleton::forward(const Pose& pose) const {
  std::vector<glm::dmat4> world(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    const glm::dvec3 t = j.parent < 0 ? pose.rootTranslation : j.restTranslation;
    const glm::dquat r = i < pose.rotations.size() ? j.restRotation * pose.rotations[i] : j.restRotation;
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r);
    world[i] = j.parent < 0 ? local : world[static_cast<size_t>(j.parent)] * local;
  }
  return world;
}

void Skeleton::clampToRanges(Pose& pose) const {
  for (size_t i = 0; i < joints_.size() && i < pose.rotations.size(); ++i)
    if (const auto& range = joints_[i].limits) pose.rotations[i] = clampToRange(*range, pose.rotations[i]);
}

glm::dquat rotationFromEulerXYZ(const glm::dvec3& d) {
  const glm::dvec3 r = glm::radians(d);
  return glm::angleAxis(r.x, glm::dvec3(1, 0, 0)) * glm::angleAxis(r.y, glm::dvec3(0, 1, 0)) *
         glm::angleAxis(r.z, glm::dvec3(0, 0, 1));
}

glm::dvec3 eulerXYZFromRotation(const glm::dquat& q) {
  const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
  const double m13 = m[2][0], m23 = m[2][1], m33 = m[2][2], m12 = m[1][0], m11 = m[0][0], m32 = m[1][2], m22 = m[1][1];
  glm::dvec3 e;
  e.y = std::asin(std::clamp(m13, -1.0, 1.0));
  if (std::fabs(m13) < 0.9999999) {
    e.x = std::atan2(-m23, m33);
    e.z = std::atan2(-m12, m11);
  } else {
    e.x = std::atan2(m32, m22);
    e.z = 0.0;
  }
  return glm::degrees(e);
}

glm::dquat clampToRange(const RangeOfMotion& range, const glm::dquat& q) {
  if (withinRange(range, q, 0)) return q;
  return rotationFromEulerXYZ(range.clamp(eulerXYZFromRotation(q)));
}

bool withinRange(const RangeOfMotion& range, const glm::dquat& q, double toleranceDegrees) {
  return range.contains(eulerXYZFromRotation(q), toleranceDegrees);
}

}  // namespace animconv::figure
