#include "figure/kinematics.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace animconv::figure {

Pose restPose(const FigureModel& figure) {
  Pose p;
  p.rotations.assign(figure.joints.size(), glm::dquat(1.0, 0.0, 0.0, 0.0));
  if (!figure.joints.empty()) p.rootTranslation = figure.joints[0].restTranslation;
  return p;
}

std::vector<glm::dmat4> forwardKinematics(const FigureModel& figure, const Pose& pose) {
  std::vector<glm::dmat4> world(figure.joints.size());
  for (size_t i = 0; i < figure.joints.size(); ++i) {
    const Joint& j = figure.joints[i];
    const glm::dvec3 t = j.parent < 0 ? pose.rootTranslation : j.restTranslation;
    const glm::dquat r = i < pose.rotations.size() ? j.restRotation * pose.rotations[i] : j.restRotation;
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r);
    world[i] = j.parent < 0 ? local : world[size_t(j.parent)] * local;
  }
  return world;
}

// Intrinsic X then Y then Z about the joint's axes: R = Rx * Ry * Rz (three.js's 'XYZ').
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

}  // namespace animconv::figure
