#include "dialogue/plan_dialogue.h"

#include "core/error.h"
#include "dialogue/agent.h"

namespace animconv::dialogue {

namespace {

std::vector<Mind> makeMinds(const scene::Scene& s, const std::vector<std::string>& names) {
  std::vector<Mind> minds;
  for (size_t i = 0; i < names.size(); ++i) {
    const scene::Mind& spec = s.world.mind(names[i]);
    Mind m(s.world, names, names[i], names[1 - i]);
    for (const auto& a : s.world.common) m.learn(a);
    for (const auto& a : spec.beliefs) m.beliefs.believe(a);
    if (auto it = spec.beliefsAbout.find(m.other); it != spec.beliefsAbout.end())
      for (const auto& a : it->second) m.aboutOther.believe(a);
    for (const auto& g : spec.goals) m.goals.push_back(Goal{g, ""});
    minds.push_back(std::move(m));
  }
  return minds;
}

}  // namespace

Dialogue planDialogue(const scene::Scene& s) {
  std::vector<std::string> names;
  for (const auto& a : s.agents) names.push_back(a.name);
  std::vector<Mind> minds = makeMinds(s, names);
  scene::World truth = s.world;

  Dialogue d;
  d.scene = s.name;
  bool anyGoal = false;
  for (const Mind& m : minds)
    for (const Goal& g : m.goals) {
      anyGoal = true;
      d.events.push_back(Event{-1, "adopt-goal", m.self, g.state, "", {}, ""});
    }
  if (!anyGoal) {
    if (s.document) s.document->root()["world"]["agents"].fail("no agent has a goal: there is nothing to plan a dialogue for");
    throw InputError("no agent has a goal: there is nothing to plan a dialogue for");
  }

  bool abandoned = false;
  for (int round = 0;; ++round) {
    if (static_cast<int>(d.turns.size()) >= kMaxTurns || round > 4 * kMaxTurns)
      throw Error(s.file.string() + ": world: the agents did not finish their dialogue within " +
                  std::to_string(kMaxTurns) + " turns; check the plan library for actions that undo each other");
    // The one addressed speaks first; then the last speaker may go on (§4.8: turns).
    std::vector<size_t> order = {0, 1};
    if (!d.turns.empty() && d.turns.back().addressee == names[1]) order = {1, 0};
    bool anything = false;
    for (size_t who : order) {
      Decision dec = decide(minds[who], truth);
      for (Event& e : dec.events) {
        e.afterTurn = static_cast<int>(d.turns.size()) - 1;
        if (e.type == "perform")
          for (const Atom& a : effectsOf(truth, e)) {
            truth.facts.push_back(a);
            minds[1 - who].learn(a);  // the other sees it done
          }
        if (e.type == "drop-goal") abandoned = true;
        d.events.push_back(e);
        anything = true;
      }
      if (dec.turn) {
        dec.turn->index = static_cast<int>(d.turns.size());
        // Every act updates both agents' beliefs: the new ones are part of the record.
        for (Mind& m : minds) {
          size_t before = m.beliefs.atoms().size();
          hear(m, truth, *dec.turn);
          for (size_t i = before; i < m.beliefs.atoms().size(); ++i)
            d.events.push_back(Event{dec.turn->index, "believe", m.self, m.beliefs.atoms()[i], "", {}, ""});
        }
        d.turns.push_back(*dec.turn);
        anything = true;
        break;
      }
    }
    if (!anything) break;
  }
  d.outcome = abandoned ? "goal-abandoned" : "goals-achieved";
  return d;
}

}  // namespace animconv::dialogue
