#pragma once
// `animconv plan`: the scene's agents (two to four) converse until none has anything to do
// (§4.1). Every act has a speaker and an addressee, and every agent present hears it.
#include <string>
#include <vector>

#include "dialogue/dialogue.h"
#include "scene/scene.h"

namespace animconv::dialogue {

inline constexpr int kMaxTurns = 64;

// Who may take the next turn, in order: the first that has something to say or do speaks.
// The addressee of the last act first (the one asked or requested answers first); then the
// agents who heard it as bystanders, in scene order; then the last speaker, who may go on
// (after Sacks, Schegloff and Jefferson: the current speaker selects the next, else another
// self-selects, else the current speaker continues). Before the first act, nobody has been
// addressed: scene order. In a dyad: the addressee, then the speaker.
std::vector<size_t> turnOrder(const std::vector<std::string>& agents, const Turn* last);

// Throws a located InputError when no agent has a goal, and an Error when the agents do not
// finish within kMaxTurns (a world whose plan library loops).
Dialogue planDialogue(const scene::Scene& scene);

}  // namespace animconv::dialogue
