#pragma once
// Forward kinematics of a figure: the world transform of every joint from local rotations.
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "figure/figure_model.h"

namespace animconv::figure {

// A pose: one rotation per joint relative to its rest rotation (the node's rotation is
// restRotation * rotation; identity = rest) and the root's translation.
struct Pose {
  std::vector<glm::dquat> rotations;
  glm::dvec3 rootTranslation{0.0};
};

Pose restPose(const FigureModel& figure);

// World (figure-frame) transforms, one per joint: parent * T(rest translation) * R(rest) * R(pose).
std::vector<glm::dmat4> forwardKinematics(const FigureModel& figure, const Pose& pose);

// Local rotation from Euler XYZ degrees (x applied first: q = qz * qy * qx) and back, the
// convention of the joints' limits.
glm::dquat rotationFromEulerXYZ(const glm::dvec3& degrees);
glm::dvec3 eulerXYZFromRotation(const glm::dquat& q);

}  // namespace animconv::figure
