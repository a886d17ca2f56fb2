#include "dialogue/plan_dialogue.h"

#include <algorithm>

#include "core/error.h"
#include "dialogue/agent.h"
#include "dialogue/hear.h"

namespace animconv::dialogue {

namespace {

std::vector<Mind> makeMinds(const scene::Scene& s, const std::vector<std::string>& names) {
  std::vector<Mind> minds;
  for (size_t i = 0; i < names.size(); ++i) {
    const scene::Mind& spec = s.world.mind(names[i]);
    Mind m(s.world, names, names[i]);
    for (const auto& a : s.world.common) m.learn(a);
    for (const auto& a : spec.beliefs) m.beliefs.believe(a);
    for (const auto& [other, atoms] : spec.beliefsAbout)
      for (const auto& a : atoms) m.about.at(other).believe(a);
    for (const auto& g : spec.goals) m.goals.push_back(Goal{g, "", ""});
    minds.push_back(std::move(m));
  }
  return minds;
}

}  // namespace

std::vector<size_t> turnOrder(const std::vector<std::string>& agents, const Turn* last) {
  std::vector<size_t> order;
  auto indexOf = [&](const std::string& name) {
    return static_cast<size_t>(std::find(agents.begin(), agents.end(), name) - agents.begin());
  };
  auto add = [&](size_t i) {
    if (i < agents.size() && std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  };
  if (last) add(indexOf(last->addressee));
  for (size_t i = 0; i < agents.size(); ++i)
    if (!last || agents[i] != last->speaker) add(i);
  if (last) add(indexOf(last->speaker));
  return order;
}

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
    const std::vector<size_t> order = turnOrder(names, d.turns.empty() ? nullptr : &d.turns.back());
    bool anything = false;
    for (size_t who : order) {
      Decision dec = decide(minds[who], truth);
      for (Event& e : dec.events) {
        e.afterTurn = static_cast<int>(d.turns.size()) - 1;
        if (e.type == "perform")
          for (const Atom& a : effectsOf(truth, e)) {
            truth.facts.push_back(a);
            for (size_t other = 0; other < minds.size(); ++other)
              if (other != who) minds[other].learn(a);  // the others see it done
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
