#include "cli/preflight.h"

#include <fmt/core.h>

#include "behavior/behave.h"
#include "motion/animate.h"
#include "scene/placement.h"
#include "speech/synthesize.h"

namespace animconv::cli {

std::string preflight(const scene::Scene& scene) {
  speech::checkVoices(scene);
  const std::vector<figure::FigureModel> figures = motion::loadFigures(scene);
  std::vector<scene::FigurePlace> places;
  for (const auto& f : figures) places.push_back({f.measures.shoulderWidth / 2, f.measures.height});
  scene::checkPlacement(scene, places);
  behavior::checkInputs(scene);
  motion::checkInputs(scene);
  std::string voices, models;
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    voices += (i ? ", " : "") + scene.agents[i].voice;
    models += (i ? ", " : "") + scene.agents[i].figure.model;
  }
  return fmt::format("voices {} installed; figures {} read; agents and props apart; models/ read", voices, models);
}

}  // namespace animconv::cli
