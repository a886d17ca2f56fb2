#pragma once
// animation.glb read back for the tests: every node's sampled rotation and translation at
// each frame, and world transforms through the node hierarchy, computed here from the glTF
// alone (glTF's node transform T * R * S, parent first), independent of motion's skeleton.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

namespace animconv::motion::test {

class AnimationClip {
 public:
  explicit AnimationClip(const std::filesystem::path& glb);  // throws on a bad file

  const tinygltf::Model& gltf() const { return model_; }
  int frameCount() const { return frames_; }
  double fps() const { return fps_; }
  int node(const std::string& name) const;  // throws when absent
  // The node's rotation at a frame: its sampled key, else its static rotation.
  glm::dquat rotation(int node, int frame) const;
  bool animated(int node) const { return rotations_.count(node) > 0; }
  glm::dmat4 local(int node, int frame) const;
  glm::dmat4 world(int node, int frame) const;
  glm::dvec3 position(int node, int frame) const { return glm::dvec3(world(node, frame)[3]); }
  const std::map<int, std::vector<glm::dquat>>& rotations() const { return rotations_; }

 private:
  tinygltf::Model model_;
  int frames_ = 0;
  double fps_ = 30;
  std::vector<int> parent_;
  std::map<std::string, int> byName_;
  std::map<int, std::vector<glm::dquat>> rotations_;
  std::map<int, std::vector<glm::dvec3>> translations_;
};

}  // namespace animconv::motion::test
