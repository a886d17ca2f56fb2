#include "dialogue/pursue_goals.h"

#include <algorithm>
#include <set>

#include "dialogue/dialogue_acts.h"
#include "dialogue/hear.h"

namespace animconv::dialogue {

namespace {

std::string keyOf(const std::string& what, const Atom& a) {
  std::string k = what;
  for (const auto& s : a) k += " " + s;
  return k;
}

std::string keyOf(const std::string& what, const Step& s) {
  std::string k = what + " " + s.action->name;
  for (const auto& [p, v] : s.arguments()) k += " " + p + "=" + v;
  return k;
}

// The agent a goal's exchange is with: the one it helps, or the one asked to help with it.
std::string partnerOf(const Goal& g) { return g.helping.empty() ? g.helper : g.helping; }

// Whom an agent speaks to about a goal: its partner in it; without one, the last agent who
// spoke to it; without that, the first other agent of the scene. In a dyad, the other.
std::string addresseeFor(const Mind& m, const Goal* g) {
  if (g && !partnerOf(*g).empty()) return partnerOf(*g);
  for (auto it = m.heard.rbegin(); it != m.heard.rend(); ++it)
    if (it->addressee == m.self) return it->speaker;
  return m.others.front();
}

// The agents outside a goal's exchange, whose steps are theirs to plan (planner.h): none
// without a partner, and none in a dyad, where the partner is the only other agent.
std::set<std::string> delegatedFor(const Mind& m, const Goal& g) {
  std::set<std::string> out;
  const std::string partner = partnerOf(g);
  if (partner.empty()) return out;
  for (const auto& o : m.others)
    if (o != partner) out.insert(o);
  return out;
}

// The effect of the other's step that a later step needs: what the proposal asks them to
// bring about ("get the check made out to you"), §2.1.
Atom effectNeededLater(const Plan& p, size_t i) {
  const Step& s = p.steps[i];
  for (const auto& e : s.action->effects) {
    Atom g = substitute(e, s.binding);
    for (size_t j = i + 1; j < p.steps.size(); ++j)
      for (const auto& pre : p.steps[j].action->preconditions)
        if (substitute(pre, p.steps[j].binding) == g) return g;
  }
  return substitute(s.action->effects.front(), s.binding);
}


Event perform(Mind& m, const scene::World& w, const Step& s) {
  Event e{-1, "perform", m.self, {}, s.action->name, s.arguments(), ""};
  for (const Atom& a : effectsOf(w, e)) m.learn(a);
  return e;
}

// The goal cannot be met: say so to the one it is pursued with, and give it up.
void sayCannot(Mind& m, Decision& d, const Goal& g) {
  const bool helping = !g.helping.empty();
  Content goal = achieveContent(helping ? g.helping : m.self, g.state);
  d.turn = makeTurn(m, "inform", wrap("cannot", helping ? wrap("help", goal, m.self) : goal), addresseeFor(m, &g));
  dropGoal(m, d, "drop-goal");
}

// Whoever does the step that brings one's own goal about plans the rest: ask them for help
// (§2.1: George asks Gilbert, who does the withdrawal). True while the helper is planning.
bool askHelpOfTheOneWhoActs(Mind& m, const scene::World& w, Decision& d, const Goal& g) {
  if (!g.helping.empty()) return false;
  if (!g.helper.empty() && m.agreedWith(g.helper).empty()) return true;
  std::optional<Step> top = achievingStep(w, m.beliefs, g.state);
  if (!top || top->actor() == m.self || !m.agreedWith(top->actor()).empty()) return false;
  m.goals.back().helper = top->actor();
  if (m.stated.insert(keyOf("request", g.state)).second)
    d.turn = makeTurn(m, "request", wrap("help", achieveContent(m.self, g.state), top->actor()), top->actor());
  return true;
}

// A plan that cannot be made is said to be impossible; one that needs a fact not yet known
// asks for it, once (§2.1: "Do you have a blank check?"). True when the goal went no further.
bool sayCannotOrAsk(Mind& m, Decision& d, const Goal& g, Plan& p) {
  if (p.status == Plan::Status::NeedsInfo &&
      std::find(m.asked.begin(), m.asked.end(), p.missing) != m.asked.end())
    p.status = Plan::Status::Impossible;  // asked already and still not known
  if (p.status == Plan::Status::Impossible) {
    sayCannot(m, d, g);
    return true;
  }
  if (p.status != Plan::Status::NeedsInfo) return false;
  m.asked.push_back(p.missing);
  Content q;
  q.kind = "query";
  q.atoms = p.missing.atoms;
  q.types = p.missing.types;
  d.turn = makeTurn(m, "ask", q, addresseeFor(m, &g));
  return true;
}

// A step of an agent outside the exchange is asked of them as a goal of one's own: the
// teller asks the manager for the approval the withdrawal needs. True when one was.
bool delegateStep(Mind& m, Decision& d, const Goal& g, const Plan& p) {
  const std::set<std::string> delegated = delegatedFor(m, g);
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const std::string actor = p.steps[i].actor();
    if (!delegated.count(actor)) continue;
    Goal sub{effectNeededLater(p, i), "", actor};
    if (std::find(m.refused.begin(), m.refused.end(), sub.state) != m.refused.end()) {
      sayCannot(m, d, g);  // the one whose step it is said they cannot
      return true;
    }
    m.goals.push_back(sub);
    d.events.push_back(Event{-1, "adopt-goal", m.self, sub.state, "", {}, ""});
    if (m.stated.insert(keyOf("request", sub.state)).second)
      d.turn = makeTurn(m, "request", wrap("help", achieveContent(m.self, sub.state), actor), actor);
    return true;
  }
  return false;
}

// The helper proposes the plan, waits for it to be accepted, then states each step the other
// is to do (§2.1: every step explicit). True while the plan is still being agreed.
bool proposeAndExplain(Mind& m, Decision& d, const Goal& g, const Plan& p) {
  if (g.helping.empty()) return false;
  if (m.stated.insert(keyOf("propose", g.state)).second) {
    Content seq;
    seq.kind = "sequence";
    for (size_t i = 0; i < p.steps.size(); ++i)
      seq.parts.push_back(p.steps[i].actor() != m.self ? achieveContent(p.steps[i].actor(), effectNeededLater(p, i))
                                                       : wrap("can", doContent(p.steps[i])));
    d.turn = makeTurn(m, "propose", seq, g.helping);
    return true;
  }
  if (m.agreedWith(g.helping).empty()) return true;  // waiting for the answer to the proposal
  for (const Step& s : p.steps)
    if (s.actor() != m.self && m.stated.insert(keyOf("explain", s)).second) {
      d.turn = makeTurn(m, "inform", wrap("can", doContent(s)), s.actor());
      return true;
    }
  return false;
}

}  // namespace

void dropGoal(Mind& m, Decision& d, const std::string& type) {
  d.events.push_back(Event{-1, type, m.self, m.goals.back().state, "", {}, m.goals.back().helping});
  m.goals.pop_back();
}
// One goal after another, the most recent first, until one gives a dialogue act or waits:
// one's own next step is done at once; the other's is waited for, said once for one's own goal.
void pursueGoals(Mind& m, const scene::World& w, Decision& d) {
  for (int guard = 0; guard < 32 && !m.goals.empty(); ++guard) {
    Goal g = m.goals.back();
    if (m.beliefs.ask(Query{{g.state}, {}}).truth == Truth::True) {
      dropGoal(m, d, "achieve-goal");
      continue;
    }
    if (askHelpOfTheOneWhoActs(m, w, d, g)) return;
    Plan p = planFor(w, m.beliefs, g.state, delegatedFor(m, g));
    if (sayCannotOrAsk(m, d, g, p)) return;
    if (p.steps.empty()) continue;
    if (delegateStep(m, d, g, p) || proposeAndExplain(m, d, g, p)) return;
    const Step& first = p.steps.front();
    if (first.actor() != m.self) {
      if (g.helping.empty() && m.stated.insert(keyOf("wait", first)).second)
        d.turn = makeTurn(m, "inform", wrap("wait-for", doContent(first), m.self), first.actor());
      return;  // the other's step comes next
    }
    d.events.push_back(perform(m, w, first));
  }
}

}  // namespace animconv::dialogue
