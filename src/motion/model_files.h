#pragma once
// Where animate finds its data files (the figure models, models/handshapes.json,
// models/motion-limits.json, models/visemes.json): $ANIMCONV_MODELS, then models/ in the
// working folder, then models/ beside the scene's folder, so a run from anywhere works.
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace animconv::motion {

// Throws InputError naming the places looked in when `name` is in none of them.
std::filesystem::path findModelFile(const scene::Scene& scene, const std::string& name);

}  // namespace animconv::motion
