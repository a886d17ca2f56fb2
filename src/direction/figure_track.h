#pragma once
// What the camera frames, read from animation.glb through its contract (docs/motion.md): for
// every agent (a top node named by the agent, its joints named "<agent>/<joint>") and every
// frame, the world boxes of its head (the segments from skullbase up), each hand (from the
// radiocarpal joint out) and the whole figure, from the meshes' POSITION bounds carried by
// the joints' animated transforms. The renderer's own reader is not used: a stage reads the
// previous stage's file, not the next stage's internals.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "direction/bounds.h"

namespace animconv::direction {

struct FigureFrame {
  Bounds head, leftHand, rightHand, body;
  glm::vec3 pelvis{0.0f};     // the sacroiliac joint
  glm::vec3 chest{0.0f};      // the vt10 joint, the middle of the chest
};

class FigureTrack {
 public:
  static FigureTrack load(const std::filesystem::path& glb);

  double fps = 30;
  int64_t frameCount = 0;
  std::string scene, hash;    // asset.extras
  std::vector<std::string> agents;

  // Throws an InputError naming animation.glb when the agent has no figure in it.
  size_t agentIndex(const std::string& name) const;
  const FigureFrame& at(size_t agent, int64_t frame) const {
    return frames_[agent][static_cast<size_t>(frame)];
  }

 private:
  std::vector<std::vector<FigureFrame>> frames_;  // per agent, per frame
};

}  // namespace animconv::direction
