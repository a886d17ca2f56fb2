#include "cli/preflight.h"

#include <fmt/core.h>

#include "behavior/behave.h"
#include "language/languages.h"
#include "core/error.h"
#include "core/model_files.h"
#include "motion/animate.h"
#include "scene/placement.h"
#include "speech/synthesize.h"
#include "speech/voice_settings.h"
#include "video/score_picture.h"

namespace animconv::cli {

std::string preflight(const scene::Scene& scene) {
  language::checkLanguage(scene);
  const auto phoneSets = speech::phoneSetsOf(scene);  // checks the voices first
  speech::loadVoiceSettings(findModelFile(scene.file, "voices.json"));
  const std::vector<figure::FigureModel> figures = motion::loadFigures(scene);
  std::vector<scene::FigurePlace> places;
  for (const auto& f : figures) places.push_back({f.measures.shoulderWidth / 2, f.measures.height});
  scene::checkPlacement(scene, places);
  behavior::checkInputs(scene, phoneSets, motion::handshapeNames(scene));
  motion::checkInputs(scene);
  video::requireScoreFonts();  // the mux's, after the render: a missing font is found now
  std::string voices, models;
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    voices += (i ? ", " : "") + scene.agents[i].voice;
    models += (i ? ", " : "") + scene.agents[i].figure.model;
  }
  return fmt::format("language {}; voices {} installed and speak it; figures {} read; agents and props apart; models/ read; "
                     "the score's fonts found",
                     scene.language, voices, models);
}

int checkScene(const std::string& path) {
  scene::Scene s = scene::loadScene(path);
  std::string names = s.agents.front().name;
  for (size_t i = 1; i < s.agents.size(); ++i)
    names += (i + 1 == s.agents.size() ? " and " : ", ") + s.agents[i].name;
  const std::string checked = preflight(s);
  fmt::print("{}: valid scene '{}' with agents {}; {}\n", path, s.name, names, checked);
  return kExitOk;
}

}  // namespace animconv::cli
