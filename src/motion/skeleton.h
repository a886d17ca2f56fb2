#pragma once
// The joint hierarchy motion drives: one figure's H-Anim joints with their rest transforms
// and ranges of motion, and forward kinematics from a pose (local rotations) to world
// transforms. Built from the figure model (figure::FigureModel) or, in tests, by hand.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace animconv::motion {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;
using Mat4 = glm::dmat4;

// A range of motion in degrees for each Euler angle (XYZ, see joint_limits.h).
struct JointLimits {
  Vec3 min{-180, -180, -180};
  Vec3 max{180, 180, 180};
};

struct Joint {
  std::string name;                  // H-Anim: "r_shoulder"
  int parent = -1;
  Vec3 restTranslation{0, 0, 0};     // in the parent's frame, metres
  Quat restRotation{1, 0, 0, 0};
  std::optional<JointLimits> limits; // on the rotation relative to rest
};

// The figure's measures (root extras of models/<model>.glb), metres.
struct Measures {
  double height = 1.8;
  double armLength = 0.6;            // shoulder to wrist
  double shoulderWidth = 0.4;
  double eyeHeight = 1.68;
};

// A pose: every joint's rotation relative to its rest rotation (node rotation =
// restRotation * rotation), and the root's translation.
struct Pose {
  std::vector<Quat> rotation;
  Vec3 rootTranslation{0, 0, 0};
};

class Skeleton {
 public:
  Skeleton() = default;
  Skeleton(std::vector<Joint> joints, Measures measures);  // parents before children

  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[static_cast<size_t>(i)]; }
  const Measures& measures() const { return measures_; }
  int size() const { return static_cast<int>(joints_.size()); }
  int find(const std::string& name) const;     // -1 when absent
  int index(const std::string& name) const;    // throws Error when absent

  Pose restPose() const;
  // World (figure-space) transforms of every joint for a pose.
  std::vector<Mat4> forward(const Pose& pose) const;
  // World rotation of every joint at rest.
  const std::vector<Quat>& restWorldRotation() const { return restWorld_; }
  const std::vector<Vec3>& restWorldPosition() const { return restPosition_; }

 private:
  std::vector<Joint> joints_;
  Measures measures_;
  std::vector<Quat> restWorld_;
  std::vector<Vec3> restPosition_;
};

inline Vec3 positionOf(const Mat4& m) { return Vec3(m[3]); }
// The shortest rotation taking unit vector `from` onto unit vector `to`.
Quat rotationBetween(const Vec3& from, const Vec3& to);
inline Quat rotationOf(const Mat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }

}  // namespace animconv::motion
