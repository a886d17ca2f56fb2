#pragma once
// The rules one agent applies to its own mind at its turn (§4.1, §2.1): respond to what was
// just said to it, or else pursue its own goals (pursue_goals.h). Every agent present runs
// these same functions; only their minds differ. What it hears is in hear.h.
//   answerQuestion      answer the one who asked, from one's beliefs: yes or no, with the fact
//   leavesAnswerTo      the addressee of a question about another agent present, who does not
//                       know, leaves the answer to that agent (who heard it)
//   answerOverheard     a question about oneself put to another and left unanswered: answer it
//   adoptRequestedGoal  a request for help makes the helper's goal
//   respondToProposal   accept a plan whose steps for oneself one can do, adopting them as goals
//   pursueGoals         plan each goal (pursue_goals.h)
#include <optional>
#include <vector>

#include "dialogue/mind.h"

namespace animconv::dialogue {

struct Decision {
  std::vector<Event> events;   // silent changes: goals adopted, actions performed
  std::optional<Turn> turn;    // at most one dialogue act
};

Decision decide(Mind& m, const scene::World& w);

}  // namespace animconv::dialogue
