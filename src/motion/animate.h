#pragma once
// The animate stage (§4.5, §4.10): the score and the figure models -> both agents' poses
// and face weights at every frame of the conversation -> animation.glb.
#include <filesystem>
#include <string>

#include "behavior/score.h"
#include "scene/scene.h"

namespace animconv::motion {

struct AnimateOptions {
  bool quiet = false;
};

struct AnimateResult {
  std::string glb;          // the bytes of animation.glb
  int64_t frameCount = 0;
  double fps = 30;
  std::string hash;
};

AnimateResult animate(const scene::Scene& scene, const behavior::Score& score, const AnimateOptions& options = {});

}  // namespace animconv::motion
