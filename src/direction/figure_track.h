#pragma once
// What the camera frames, read from animation.glb through its contract (docs/motion.md): for
// every agent (a top node named by the agent, its joints named "<agent>/<joint>") and every
// frame, the world boxes of its head (the segments from skullbase up), each hand (from the
// radiocarpal joint out) and the whole figure, from the meshes' POSITION bounds carried by
// the joints' animated transforms. The renderer's own reader is not used: a stage reads the
// previous stage's file, not the next stage's internals.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::direction {

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  bool empty() const { return lo.x > hi.x; }
  void add(glm::vec3 p);
  void add(const Bounds& b);
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  bool contains(glm::vec3 p) const;
  std::vector<glm::vec3> corners() const;
};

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
