#include "motion/skeleton.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace animconv::motion {

Skeleton::Skeleton(std::vector<Joint> joints, Measures measures)
    : joints_(std::move(joints)), measures_(measures) {
  restWorld_.resize(joints_.size());
  restPosition_.resize(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    if (j.parent >= static_cast<int>(i)) throw Error("skeleton: joint '" + j.name + "' comes before its parent");
    if (j.parent < 0) {
      restWorld_[i] = j.restRotation;
      restPosition_[i] = j.restTranslation;
    } else {
      auto p = static_cast<size_t>(j.parent);
      restWorld_[i] = restWorld_[p] * j.restRotation;
      restPosition_[i] = restPosition_[p] + restWorld_[p] * j.restTranslation;
    }
  }
}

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

int Skeleton::find(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::index(const std::string& name) const {
  int i = find(name);
  if (i < 0) throw Error("figure has no joint '" + name + "'");
  return i;
}

Pose Skeleton::restPose() const {
  Pose p;
  p.rotation.assign(joints_.size(), Quat(1, 0, 0, 0));
  if (!joints_.empty()) p.rootTranslation = joints_[0].restTranslation;
  return p;
}

std::vector<Mat4> Skeleton::forward(const Pose& pose) const {
  std::vector<Mat4> world(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    Vec3 t = (i == 0) ? pose.rootTranslation : j.restTranslation;
    Mat4 local = glm::translate(Mat4(1.0), t) * glm::mat4_cast(j.restRotation * pose.rotation[i]);
    world[i] = j.parent < 0 ? local : world[static_cast<size_t>(j.parent)] * local;
  }
  return world;
}

}  // namespace animconv::motion
