#pragma once
// The figure's kinematics, defined once for every stage that poses it (§4.5): joints with
// their rest transforms and ranges of motion, a pose, forward kinematics from a pose to every
// joint's transform in the figure's frame, and the Euler angles the ranges are written in.
// A figure model (figure_model.h) is read into a Skeleton; animate (src/motion) poses it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace animconv::figure {

// A joint's range of motion: {min, max} degrees of each Euler angle (eulerXYZFromRotation) of
// its rotation relative to rest. The default is free.
struct RangeOfMotion {
  std::array<double, 2> x{-180, 180}, y{-180, 180}, z{-180, 180};
  bool contains(const glm::dvec3& eulerDegrees, double slack = 1e-6) const;
  glm::dvec3 clamp(const glm::dvec3& eulerDegrees) const;
  const std::array<double, 2>& axis(int i) const { return i == 0 ? x : i == 1 ? y : z; }  // 0 x, 1 y, 2 z
};

// The same range for the figure's other side: reflecting x negates rotations about y and z.
RangeOfMotion mirrored(const RangeOfMotion& range);

struct Joint {
  std::string name;                       // H-Anim: "r_shoulder"
  int parent = -1;                        // index into the skeleton; parents come first
  glm::dvec3 restTranslation{0.0};        // in the parent's frame, metres
  glm::dquat restRotation{1.0, 0.0, 0.0, 0.0};
  std::optional<RangeOfMotion> limits;    // none: free
};

// The figure's measures (the root's extras in models/<model>.glb), metres.
struct Measures {
  double height = 1.8;
  double armLength = 0.6;                 // shoulder to wrist
  double shoulderWidth = 0.4;
  double eyeHeight = 1.68;
};

// A pose: every joint's rotation relative to its rest rotation (the node's rotation is
// restRotation * rotation; identity = rest), and the root's translation.
struct Pose {
  std::vector<glm::dquat> rotations;
  glm::dvec3 rootTranslation{0.0};
};

class Skeleton {
 public:
  Skeleton() = default;
  Skeleton(std::vector<Joint> joints, Measures measures);  // throws Error unless parents come first

  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[static_cast<size_t>(i)]; }
  const Measures& measures() const { return measures_; }
  int size() const { return static_cast<int>(joints_.size()); }
  int find(const std::string& name) const;   // -1 when absent
  int index(const std::string& name) const;  // throws Error when absent

  Pose restPose() const;
  // Forward kinematics: every joint's transform in the figure's frame,
  // parent * T(rest translation, or the pose's root translation) * R(rest) * R(pose).
  std::vector<glm::dmat4> forward(const Pose& pose) const;
  // Every joint's rotation and position in the figure's frame at rest.
  const std::vector<glm::dquat>& restWorldRotation() const { return restWorld_; }
  const std::vector<glm::dvec3>& restWorldPosition() const { return restPosition_; }
  // Keeps every joint of `pose` that has a range within it.
  void clampToRanges(Pose& pose) const;

 private:
  std::vector<Joint> joints_;
  Measures measures_;
  std::vector<glm::dquat> restWorld_;
  std::vector<glm::dvec3> restPosition_;
};

// Euler angles in degrees, intrinsic about the joint's own axes, x first, then the new y,
// then the new z: R = Rx(x) * Ry(y) * Rz(z) (three.js's 'XYZ'), the convention of every
// range of motion. eulerXYZFromRotation gives y in [-90, 90].
glm::dquat rotationFromEulerXYZ(const glm::dvec3& degrees);
glm::dvec3 eulerXYZFromRotation(const glm::dquat& q);

// The nearest rotation (per Euler angle) inside the range; q itself when it is inside.
glm::dquat clampToRange(const RangeOfMotion& range, const glm::dquat& q);
bool withinRange(const RangeOfMotion& range, const glm::dquat& q, double toleranceDegrees = 0.01);

}  // namespace animconv::figure
