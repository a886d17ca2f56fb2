#pragma once
// `animconv plan`: the scene's two agents converse until neither has anything to say (§4.1).
#include "dialogue/dialogue.h"
#include "scene/scene.h"

namespace animconv::dialogue {

inline constexpr int kMaxTurns = 64;

// Throws a located InputError when no agent has a goal, and an Error when the agents do not
// finish within kMaxTurns (a world whose plan library loops).
Dialogue planDialogue(const scene::Scene& scene);

}  // namespace animconv::dialogue
