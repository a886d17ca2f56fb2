#pragma once
// The planner each agent runs on its own beliefs (§4.1): backward chaining from a goal
// through the plan library's action schemas. A precondition the agent holds true is used;
// one it cannot establish and no action achieves is what it needs to find out (a question);
// one it holds false closes that way. The search is bounded in depth and in nodes.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dialogue/beliefs.h"

namespace animconv::dialogue {

struct Step {
  const scene::ActionSchema* action = nullptr;
  Binding binding;
  std::string actor() const { return binding.at(action->actor); }
  std::map<std::string, std::string> arguments() const;  // the bound parameters
};

struct Plan {
  enum class Status { Complete, NeedsInfo, Impossible };
  Status status = Status::Impossible;
  std::vector<Step> steps;   // in the order they are to be done
  Query missing;             // NeedsInfo: what the agent must find out first
  Atom achieved;             // Complete: the ground atom the last step brings about
};

inline constexpr int kMaxPlanDepth = 6;
inline constexpr int kMaxPlanNodes = 4000;

// `delegated`: agents whose steps are theirs to plan (a third party to the exchange the goal
// belongs to): once such a step's actor is found, its other preconditions are left to them,
// and the step goes into the plan to be asked of them (plan_dialogue.h). In a dyad it is empty.
Plan planFor(const scene::World& world, const Beliefs& beliefs, const Atom& goal,
             const std::set<std::string>& delegated = {});

// The action that would bring the goal about and who would do it, found from the
// preconditions on its actor alone ("teller ?teller"): what an agent knows of a plan whose
// details are another's business.
std::optional<Step> achievingStep(const scene::World& world, const Beliefs& beliefs, const Atom& goal);

// The preconditions of an action that a question about `pre` asks at the same time: the
// modifiers (adjectives, prepositions) on its one new variable, "a blank check".
Query questionFor(const scene::World& world, const scene::ActionSchema& action, const Binding& b, size_t pre);

}  // namespace animconv::dialogue
