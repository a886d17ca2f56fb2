#pragma once
// A figure model read back from models/<model>.glb: what motion needs to pose it (its
// skeleton, segment lengths, the face's morph targets) and the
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

#include "figure/kinematics.h"

namespace animconv::figure {

// A joint as the model file holds it: its kinematics (kinematics.h; the model gives every
// joint a range of motion) and where it sits in the glTF.
struct ModelJoint : Joint {
  std::vector<int> children;
  int node = -1;                   // index into gltf.nodes
  double segmentLength = 0.0;      // from the joint to `end`
  glm::dvec3 end{0.0};             // the tip of the segment it moves, in its local frame
  bool hasMorphTargets = false;    // its mesh carries the face's targets
};

struct FigureModel {
  std::filesystem::path file;
  std::string model;  // "jack-tall"
  Measures measures;
  std::vector<ModelJoint> joints;
  std::map<std::string, int> jointIndex;
  std::vector<std::string> targetNames;     // the face's morph targets (AU1 ... viseme_X)
  std::map<std::string, double> jawOpeningDegrees;  // target -> temporomandibular x rotation
  tinygltf::Model gltf;

  const ModelJoint& joint(const std::string& name) const;  // throws if absent
  std::optional<int> find(const std::string& name) const;
  std::vector<int> morphJoints() const;  // joints whose meshes carry the targets
  Skeleton skeleton() const;             // the joints and measures, to pose
};

// Reads and checks a figure model; a missing file, a glTF error or a missing joint, limit
// or extra is an InputError / Error naming the file and the glTF path ("nodes[12].extras.limits").
FigureModel loadFigureModel(const std::filesystem::path& path);
// The same from the file's bytes (`path` names it in errors).
FigureModel parseFigureModel(const std::string& bytes, const std::filesystem::path& path);

// The H-Anim joints every figure model has.
const std::vector<std::string>& requiredJointNames();

}  // namespace animconv::figure
