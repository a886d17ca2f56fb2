#pragma once
// The rules one agent applies to its own mind (§4.1, §2.1). Both agents run these same
// functions; only their minds differ.
//   answerQuestion      answer from one's beliefs: yes or no, with the fact
//   adoptRequestedGoal  a request for help makes the helper's goal
//   respondToProposal   accept a plan whose steps for oneself one can do, adopting them as goals
//   pursueGoals         plan each goal: ask about an unknown precondition, request help,
//                       propose the plan, state each step, act, say one waits, or say it cannot
//   hear                every act updates the hearer's and the speaker's beliefs
#include <optional>
#include <vector>

#include "dialogue/mind.h"

namespace animconv::dialogue {

struct Decision {
  std::vector<Event> events;   // silent changes: goals adopted, actions performed
  std::optional<Turn> turn;    // at most one dialogue act
};

Decision decide(Mind& m, const scene::World& w);
void hear(Mind& m, const scene::World& w, const Turn& t);
// The ground effects of a performed action.
std::vector<Atom> effectsOf(const scene::World& w, const Event& perform);

}  // namespace animconv::dialogue
