#pragma once
// The H-Anim (ISO/IEC 19774) joint hierarchy of a Jack-like figure with its rest positions
// and ranges of motion. Rest rotations are the identity: every joint's axes are the
// figure's (x to its left, y up, z forward), so a limit reads the same on every joint.
#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "figure/anthropometry.h"

namespace animconv::figure {

// Degrees, Euler XYZ about the joint's local axes: {min, max} per axis.
struct JointLimits {
  std::array<float, 2> x{0.0f, 0.0f};
  std::array<float, 2> y{0.0f, 0.0f};
  std::array<float, 2> z{0.0f, 0.0f};
};

struct JointSpec {
  std::string name;
  int parent = -1;          // index into the skeleton; parents come before children
  glm::vec3 position{0.0f}; // rest position in the figure's frame
  glm::vec3 end{0.0f};      // where the segment the joint moves ends (its tip)
  JointLimits limits;
};

// Ordered depth-first from humanoid_root, so a parent always precedes its children.
std::vector<JointSpec> buildSkeleton(const BodyLandmarks& body);

// A mirrored limit for the figure's right side: reflecting x negates rotations about y and z.
JointLimits mirrorLimits(const JointLimits& left);

}  // namespace animconv::figure
