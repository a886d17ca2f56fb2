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

// Every bound parameter has a value of its declared type (a card is not a ticket).
bool typed(const scene::World& w, const scene::ActionSchema& a, const Binding& b) {
  for (const auto& [param, value] : b) {
    auto t = a.types.find(param);
    if (t == a.types.end() || t->second == "thing" || t->second == "agent") continue;
    if (scene::isNumber(value)) continue;
    const scene::Entity* e = w.findEntity(value);
    if (!e || e->conceptName != t->second) return false;
  }
  return true;
}

// An action already being planned higher up is not used again (no circular plans).
bool achievable(const scene::World& w, const std::string& predicate,
                const std::vector<const scene::ActionSchema*>& active) {
  for (const auto& a : w.actions) {
    if (std::find(active.begin(), active.end(), &a) != active.end()) continue;
    for (const auto& e : a.effects)
      if (e[0] == predicate) return true;
  }
  return false;
}

class Search {
 public:
  Search(const scene::World& w, const Beliefs& b, const std::set<std::string>& delegated)
      : world_(w), beliefs_(b), delegated_(delegated) {}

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
      if (std::find(active_.begin(), active_.end(), &action) != active_.end()) continue;
      for (const auto& effect : action.effects) {
        Binding b;
        if (!match(effect, g, b) || !typed(world_, action, b)) continue;
        active_.push_back(&action);
        Plan p = precondition(action, b, 0, {}, depth);
        active_.pop_back();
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
    if (++nodes_ > kMaxPlanNodes || !typed(world_, action, b)) return Plan{};
    auto actor = b.find(action.actor);
    const bool theirs = actor != b.end() && delegated_.count(actor->second) > 0;
    if (i == action.preconditions.size() || theirs) {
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
      if (!achievable(world_, pre[0], active_)) return Plan{};
    }
    if (achievable(world_, pre[0], active_)) {
      Plan sub = goal(pre, depth + 1);
      if (sub.status != Plan::Status::Complete) return sub;
      Binding next = b;
      if (!match(pre, sub.achieved, next) || !typed(world_, action, next)) return Plan{};
      steps.insert(steps.end(), sub.steps.begin(), sub.steps.end());
      return precondition(action, next, i + 1, steps, depth);
    }
    return needs(q);
  }

  static Plan needs(const Query& q) {
    Plan ask;
    ask.status = Plan::Status::NeedsInfo;
    ask.missing = q;
    return ask;
  }

  const scene::World& world_;
  const Beliefs& beliefs_;
  const std::set<std::string>& delegated_;
  std::vector<const scene::ActionSchema*> active_;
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

std::optional<Step> achievingStep(const scene::World& world, const Beliefs& beliefs, const Atom& goal) {
  for (const auto& action : world.actions)
    for (const auto& effect : action.effects) {
      Binding b;
      if (!match(effect, goal, b)) continue;
      if (!b.count(action.actor)) {
        Query q;
        for (const auto& pre : action.preconditions)
          if (variablesOf(pre) == std::set<std::string>{action.actor}) q.atoms.push_back(pre);
        q.types[action.actor] = "agent";
        if (q.atoms.empty()) continue;
        auto ways = beliefs.solve(q, 1);
        if (ways.empty()) continue;
        b.insert(ways.front().binding.begin(), ways.front().binding.end());
      }
      return Step{&action, b};
    }
  return std::nullopt;
}

Plan planFor(const scene::World& world, const Beliefs& beliefs, const Atom& goal,
             const std::set<std::string>& delegated) {
  Search s(world, beliefs, delegated);
  return s.goal(goal, 0);
}

}  // namespace animconv::dialogue
