#pragma once
// Where the face and gaze generators find their data files (models/visemes.json,
// models/gaze-defaults.json): $ANIMCONV_MODELS, then models/ in the working folder, then
// models/ beside the scene's folder (scenes/../models), so a run from anywhere in the
// checkout finds them.
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace animconv::behavior {

std::filesystem::path modelFile(const scene::Scene& scene, const std::string& name);

}  // namespace animconv::behavior
