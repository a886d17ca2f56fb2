#include "dialogue/agent.h"

#include <algorithm>

#include "dialogue/dialogue_acts.h"
#include "dialogue/pursue_goals.h"

namespace animconv::dialogue {

namespace {

bool mentions(const std::vector<Atom>& atoms, const std::string& name) {
  for (const auto& a : atoms)
    if (std::find(a.begin() + 1, a.end(), name) != a.end()) return true;
  return false;
}

// The addressee of a question about another agent present, who does not know the answer,
// leaves it to them rather than say "I do not know": they heard it too.
bool leavesAnswerTo(const Mind& m, const Turn& q) {
  Query query{q.content.atoms, q.content.types};
  if (m.beliefs.ask(query).truth != Truth::Unknown || mentions(query.atoms, m.self)) return false;
  for (const auto& o : m.others)
    if (o != q.speaker && mentions(query.atoms, o)) return true;
  return false;
}

// A question about oneself put to another, who left it unanswered (the addressee had the first
// turn, plan_dialogue.h): the overhearer answers the one who asked. Never in a dyad.
bool answerOverheard(const Mind& m, const Turn& q) {
  return q.act == "ask" && q.addressee != m.self && q.speaker != m.self && m.respondedTo < q.index &&
         mentions(q.content.atoms, m.self);
}

Turn answerQuestion(Mind& m, const Turn& q) {
  Query query{q.content.atoms, q.content.types};
  Proof p = m.beliefs.ask(query);
  Content a;
  a.kind = "answer";
  a.parts = {q.content};
  if (p.truth == Truth::True) {
    a.binding = p.binding;
    a.atoms = p.evidence;
  } else if (p.truth == Truth::False) {
    a.polarity = false;
    a.atoms = p.evidence;
  } else if (mentions(query.atoms, m.self)) {
    a.polarity = false;  // an agent knows what it has: what it does not believe is not so
  } else {
    a.known = false;
  }
  return makeTurn(m, "answer", a, q.speaker);
}

void adoptRequestedGoal(Mind& m, const Turn& request, Decision& d) {
  const Content& achieve = request.content.parts.at(0);
  Goal g{achieve.atoms.at(0), request.speaker, ""};
  m.goals.push_back(g);
  d.events.push_back(Event{-1, "adopt-goal", m.self, g.state, "", {}, g.helping});
}

Turn respondToProposal(Mind& m, const scene::World& w, const Turn& proposal, Decision& d) {
  const Content& plan = proposal.content;
  Content accept;
  accept.kind = "accept";
  for (const Content& step : plan.parts) {
    if (step.kind != "achieve" || step.agent != m.self) continue;
    if (planFor(w, m.beliefs, step.atoms.at(0)).status == Plan::Status::Impossible)
      return makeTurn(m, "inform", wrap("cannot", step), proposal.speaker);
    accept.parts.push_back(step);
  }
  for (const Content& step : accept.parts) {
    m.goals.push_back(Goal{step.atoms.at(0), "", ""});
    d.events.push_back(Event{-1, "adopt-goal", m.self, step.atoms.at(0), "", {}, ""});
  }
  m.agreed[proposal.speaker] = plan.parts;
  return makeTurn(m, "accept", accept, proposal.speaker);
}

}  // namespace

Decision decide(Mind& m, const scene::World& w) {
  Decision d;
  if (!m.heard.empty()) {
    const Turn& last = m.heard.back();
    if (last.addressee == m.self && m.respondedTo < last.index) {
      m.respondedTo = last.index;
      const std::string& kind = last.content.kind;
      if (last.act == "ask" && leavesAnswerTo(m, last)) return d;
      if (last.act == "ask") {
        d.turn = answerQuestion(m, last);
        return d;
      }
      if (last.act == "request") adoptRequestedGoal(m, last, d);
      if (last.act == "propose") {
        d.turn = respondToProposal(m, w, last, d);
        return d;
      }
      if (last.act == "inform" && kind == "wait-for" && last.content.parts.at(0).agent == m.self) {
        Content allRight;
        allRight.kind = "accept";
        d.turn = makeTurn(m, "accept", allRight, last.speaker);
        return d;
      }
      if (last.act == "inform" && kind == "cannot") {
        // The helper cannot help: the goals it was to help with are given up, and a plan that
        // needs them of that helper is no longer one (a goal of another's it served fails too).
        while (!m.goals.empty() && m.goals.back().helping.empty()) {
          m.refused.push_back(m.goals.back().state);
          dropGoal(m, d, "drop-goal");
        }
        return d;
      }
    }
    if (answerOverheard(m, last)) {
      m.respondedTo = last.index;
      d.turn = answerQuestion(m, last);
      return d;
    }
  }
  pursueGoals(m, w, d);
  return d;
}

}  // namespace animconv::dialogue
