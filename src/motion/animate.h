#pragma once
// The animate stage (§4.5, §4.10): the score and the figure models -> every agent's pose
// and face weights at every frame of the conversation -> animation.glb.
#include <filesystem>
#include <string>

#include <vector>

#include "behavior/score.h"
#include "figure/figure_model.h"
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

// Every agent's figure model, models/<figure.model>.glb, in the scene's order; a model that is
// not there is an error at the agent's figure.model, one that cannot be read names what in it.
std::vector<figure::FigureModel> loadFigures(const scene::Scene& scene);

// Reads what animate will read besides score.json and the figures (handshapes, motion limits,
// visemes), for `animconv check`.
void checkInputs(const scene::Scene& scene);
// The shapes of models/handshapes.json, which behave's poses may name (BehaveOptions::handshapes).
std::vector<std::string> handshapeNames(const scene::Scene& scene);

}  // namespace animconv::motion
