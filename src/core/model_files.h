#pragma once
// Where the stages find their data files in models/ (figure models, gestures.json,
// handshapes.json, motion-limits.json, visemes.json, gaze-defaults.json): $ANIMCONV_MODELS,
// then models/ in the working folder, then models/ beside the scene's folder
// (scenes/../models), so a run from anywhere in the checkout finds them.
#include <filesystem>
#include <string>

namespace animconv {

// Throws InputError naming the places looked in when `name` is in none of them.
// `sceneFile` may be empty (a scene built in memory).
std::filesystem::path findModelFile(const std::filesystem::path& sceneFile, const std::string& name);

}  // namespace animconv
