#pragma once
// The rules of an agent's own goals (§2.1), the most recent goal first: ask about an unknown
// precondition, request help of the agent who does the step that achieves it, ask a step of an
// agent outside the exchange (delegation), propose the plan and state each step, act, say one
// waits, or say it cannot.
#include <string>

#include "dialogue/agent.h"

namespace animconv::dialogue {

// Pursues the goals until one gives a dialogue act or waits for another agent.
void pursueGoals(Mind& m, const scene::World& w, Decision& d);

// Gives up the most recent goal, recorded as an event of `type` ("drop-goal", "achieve-goal").
void dropGoal(Mind& m, Decision& d, const std::string& type);

}  // namespace animconv::dialogue
