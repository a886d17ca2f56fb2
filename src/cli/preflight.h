#pragma once
// What `animconv check` makes sure of before a run: the scene, and everything the later stages
// will need from this machine and from models/, read now rather than found missing a stage
// later. `run` makes the same checks before its first stage.
#include <string>

#include "scene/scene.h"

namespace animconv::cli {

// Throws the error the stage that needs it would give, located where the scene or the
// models/ file says it: a voice Festival has not installed, a figure model missing or
// unreadable, agents standing inside each other, a prop in a figure's place, a malformed
// gesture, handshape, viseme or gaze table, an emblem's unknown action unit. Returns a
// one-line account of what was checked.
std::string preflight(const scene::Scene& scene);

// `animconv check`: reads the scene, runs preflight and prints what it found valid; returns
// the exit code (an error is thrown, as from any stage).
int checkScene(const std::string& path);

}  // namespace animconv::cli
