#pragma once
// The rules one agent applies to its own mind (§4.1, §2.1). Every agent present runs these
// same functions; only their minds differ.
//   answerQuestion      answer the one who asked, from one's beliefs: yes or no, with the fact
//   leavesAnswerTo      the addressee of a question about another agent present, who does not
//                       know, leaves the answer to that agent (who heard it)
//   answerOverheard     a question about oneself put to another and left unanswered: answer it
//   adoptRequestedGoal  a request for help makes the helper's goal
//   respondToProposal   accept a plan whose steps for oneself one can do, adopting them as goals
//   pursueGoals         plan each goal: ask about an unknown precondition, request help of the
//                       agent who does the step that achieves it, ask a step of an agent outside
//                       the exchange of them (delegation), propose the plan, state each step,
//                       act, say one waits, or say it cannot
//   hear                every act updates every hearer's beliefs, the overhearers' too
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
