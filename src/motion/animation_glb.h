#pragma once
// animation.glb (its layout: docs/motion.md): both figures
// placed on the stage and coloured from the scene, one animation "conversation" with a key
// at every frame i / fps: a rotation channel for every joint, the root's translation, and a
// weights channel for every mesh with morph targets. asset.extras carries fps, frameCount,
// duration, the scene's name and a hash of the file's bytes. Standard glTF 2.0 only, so the
// Khronos validator and Blender's importer read it.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "figure/figure_model.h"
#include "motion/agent_motion.h"

namespace animconv::motion {

struct AgentTrack {
  std::string name;                                  // "Gilbert": the top node and node prefix
  const figure::FigureModel* figure = nullptr;
  Placement placement;
  std::map<std::string, std::array<double, 3>> colors;  // material name -> linear RGB
  std::vector<AgentFrame> frames;                    // one per frame
};

struct AnimationInfo {
  double fps = 30;
  int64_t frameCount = 0;
  double duration = 0;
  std::string scene;
};

// The file's bytes; deterministic for the same tracks.
std::string buildAnimationGlb(const std::vector<AgentTrack>& agents, const AnimationInfo& info);

// The hash written into asset.extras.hash: FNV-1a 64 of the file with the hash's sixteen
// hex digits set to '0'.
std::string animationHash(std::string bytes);

}  // namespace animconv::motion
