#pragma once
// The H-Anim (ISO/IEC 19774) joint hierarchy of a Jack-like figure with its rest positions
// and ranges of motion, as the generator builds it (the model file's joints are read back as
// kinematics.h's Joint). Rest rotations are the identity: every joint's axes are the
// figure's (x to its left, y up, z forward), so a limit reads the same on every joint.
#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "figure/anthropometry.h"
#include "figure/kinematics.h"

namespace animconv::figure {

struct JointSpec {
  std::string name;
  int parent = -1;          // index into the skeleton; parents come before children
  glm::vec3 position{0.0f}; // rest position in the figure's frame
  glm::vec3 end{0.0f};      // where the segment the joint moves ends (its tip)
  RangeOfMotion limits;
};

// Ordered depth-first from humanoid_root, so a parent always precedes its children.
std::vector<JointSpec> buildSkeleton(const BodyLandmarks& body);

}  // namespace animconv::figure
