#pragma once
// A figure model read back from models/<model>.glb: what motion needs to pose it (joints,
// rest transforms, ranges of motion, segment lengths, the face's morph targets) and the
// glTF model itself, whose meshes and materials motion copies into animation.glb.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

namespace animconv::figure {

// Degrees, Euler XYZ about the joint's local axes: {min, max}.
struct RangeOfMotion {
  std::array<double, 2> x{0, 0}, y{0, 0}, z{0, 0};
  bool contains(const glm::dvec3& eulerDegrees, double slack = 1e-6) const;
  glm::dvec3 clamp(const glm::dvec3& eulerDegrees) const;
};

struct Joint {
  std::string name;
  int parent = -1;                 // index into FigureModel::joints; parents come first
  std::vector<int> children;
  int node = -1;                   // index into gltf.nodes
  glm::dvec3 restTranslation{0.0};  // local, metres
  glm::dquat restRotation{1.0, 0.0, 0.0, 0.0};
  RangeOfMotion limits;
  double segmentLength = 0.0;      // from the joint to `end`
  glm::dvec3 end{0.0};             // the tip of the segment it moves, in its local frame
  bool hasMorphTargets = false;    // its mesh carries the face's targets
};

struct FigureModel {
  std::filesystem::path file;
  std::string model;  // "jack-tall"
  double height = 0, armLength = 0, shoulderWidth = 0, eyeHeight = 0;
  std::vector<Joint> joints;
  std::map<std::string, int> jointIndex;
  std::vector<std::string> targetNames;     // the face's morph targets (AU1 ... viseme_X)
  std::map<std::string, double> jawOpeningDegrees;  // target -> temporomandibular x rotation
  tinygltf::Model gltf;

  const Joint& joint(const std::string& name) const;  // throws if absent
  std::optional<int> find(const std::string& name) const;
  std::vector<int> morphJoints() const;  // joints whose meshes carry the targets
};

// Reads and checks a figure model; a missing file, a glTF error or a missing joint, limit
// or extra is an InputError / Error naming the file and the glTF path ("nodes[12].extras.limits").
FigureModel loadFigureModel(const std::filesystem::path& path);

// The H-Anim joints every figure model has.
const std::vector<std::string>& requiredJointNames();

}  // namespace animconv::figure
