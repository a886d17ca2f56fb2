#include "dialogue/planner.h"

#include <algorithm>
#include <set>

namespace animconv::dialogue {

using scene::isVariable;

std::map<std::string, std::string> Step::arguments() const {
  std::map<std::string, std::string> out;
  for (const auto& p : action->parameters)
    if (auto it = binding.find(p); it != binding.end()) out[p] = it->second;
  return out;
}

namespace {

std::set<std::string> variablesOf(const Atom& a) {
  std::set<std::string> out;
  for (size_t i = 1; i < a.size(); ++i)
    if (isVariable(a[i])) out.insert(a[i]);
  return out;
}

bool achievable(const scene::World& w, const std::string& predicate) {
  for (const auto& a : w.actions)
    for (const auto& e : a.effects)
      if (e[0] == predicate) return true;
  return false;
}

class Search {
 public:
  Search(const scene::World& w, const Beliefs& b) : world_(w), beliefs_(b) {}

  Plan goal(const Atom& g, int depth) {
    Plan impossible;
    if (depth > kMaxPlanDepth || ++nodes_ > kMaxPlanNodes) return impossible;
    Proof known = beliefs_.ask(Query{{g}, {}});
    if (known.truth == Truth::True) {
      Plan done;
      done.status = Plan::Status::Complete;
      done.achieved = substitute(g, known.binding);
      return done;
    }
    Plan best = impossible;
    for (const auto& action : world_.actions) {
      for (const auto& effect : action.effects) {
        Binding b;
        if (!match(effect, g, b)) continue;
        Plan p = precondition(action, b, 0, {}, depth);
        if (p.status == Plan::Status::Complete) {
          p.achieved = substitute(effect, p.steps.back().binding);
          return p;
        }
        if (p.status == Plan::Status::NeedsInfo && best.status == Plan::Status::Impossible) best = p;
      }
    }
    return best;
  }

 private:
  // Establishes preconditions i.. of the action under binding b, after the steps so far.
  Plan precondition(const scene::ActionSchema& action, const Binding& b, size_t i, std::vector<Step> steps,
                    int depth) {
    if (++nodes_ > kMaxPlanNodes) return Plan{};
    if (i == action.preconditions.size()) {
      Plan done;
      done.status = Plan::Status::Complete;
      steps.push_back(Step{&action, b});
      done.steps = std::move(steps);
      return done;
    }
    Atom pre = substitute(action.preconditions[i], b);
    Query q = isGround(pre) ? Query{{pre}, {}} : questionFor(world_, action, b, i);
    std::vector<Proof> ways = beliefs_.solve(q);
    Plan best;
    for (const Proof& way : ways) {
      Binding next = b;
      next.insert(way.binding.begin(), way.binding.end());
      Plan p = precondition(action, next, i + 1, steps, depth);
      if (p.status == Plan::Status::Complete) return p;
      if (p.status == Plan::Status::NeedsInfo && best.status == Plan::Status::Impossible) best = p;
    }
    if (!ways.empty()) return best;
    if (beliefs_.ask(q).truth == Truth::False) {
      if (!achievable(world_, pre[0])) return Plan{};
    }
    if (achievable(world_, pre[0])) {
      Plan sub = goal(pre, depth + 1);
      if (sub.status != Plan::Status::Complete) return sub;
      Binding next = b;
      if (!match(pre, sub.achieved, next)) return Plan{};
      steps.insert(steps.end(), sub.steps.begin(), sub.steps.end());
      return precondition(action, next, i + 1, steps, depth);
    }
    Plan ask;
    ask.status = Plan::Status::NeedsInfo;
    ask.missing = q;
    return ask;
  }

  const scene::World& world_;
  const Beliefs& beliefs_;
  int nodes_ = 0;
};

}  // namespace

Query questionFor(const scene::World& world, const scene::ActionSchema& action, const Binding& b, size_t pre) {
  Query q;
  Atom first = substitute(action.preconditions[pre], b);
  q.atoms.push_back(first);
  std::set<std::string> vars = variablesOf(first);
  for (size_t j = pre + 1; j < action.preconditions.size(); ++j) {
    Atom other = substitute(action.preconditions[j], b);
    std::set<std::string> v = variablesOf(other);
    if (v.empty() || !std::includes(vars.begin(), vars.end(), v.begin(), v.end())) continue;
    // Only modifiers describe the variable inside the same noun phrase.
    if (world.predicate(other[0]).isModifier()) q.atoms.push_back(other);
  }
  for (const auto& v : vars)
    if (auto it = action.types.find(v); it != action.types.end()) q.types[v] = it->second;
  return q;
}

Plan planFor(const scene::World& world, const Beliefs& beliefs, const Atom& goal) {
  Search s(world, beliefs);
  return s.goal(goal, 0);
}

}  // namespace animconv::dialogue
