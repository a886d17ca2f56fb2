#pragma once
// The contents of the dialogue acts an agent puts (§2.1), built the same way by the rules that
// answer (agent.h) and the rules that pursue a goal (pursue_goals.h): a state to achieve, a
// step to do, one content inside another ("help", "can", "cannot", "wait-for"), and the turn
// that carries it from the agent to its addressee.
#include <string>

#include "dialogue/mind.h"

namespace animconv::dialogue {

Content achieveContent(const std::string& agent, const Atom& state);
Content doContent(const Step& s);
Content wrap(const std::string& kind, Content inner, const std::string& agent = "");
Turn makeTurn(const Mind& m, const std::string& act, Content content, const std::string& addressee);

}  // namespace animconv::dialogue
