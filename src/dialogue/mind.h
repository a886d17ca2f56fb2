#pragma once
// One agent's mind while the dialogue runs: its beliefs, its beliefs about each other agent,
// its goals (they change: a request makes a helper's goal, an accepted proposal a step's goal),
// the plans it has agreed with each partner, and its memory of what has been said. Every agent
// present has one of these and runs the same rules on it (agent.h): "copies of an identical
// program having different knowledge of the world" (§1).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dialogue/beliefs.h"
#include "dialogue/dialogue.h"
#include "dialogue/planner.h"

namespace animconv::dialogue {

struct Goal {
  Atom state;
  std::string helping;   // the agent whose goal this is, when adopted to help them
  std::string helper;    // the agent asked to help with it, when delegated
};

struct Mind {
  std::string self;
  std::vector<std::string> others;                       // the other agents present, in scene order
  Beliefs beliefs;
  std::map<std::string, Beliefs> about;                  // per other agent: what it believes they believe
  std::vector<Goal> goals;                               // the most recent last
  std::map<std::string, std::vector<Content>> agreed;    // per partner: the steps of the plan both accepted
  std::vector<Turn> heard;                               // the dialogue so far, as this agent remembers it
  std::vector<Query> asked;                              // questions it has put
  std::set<std::string> stated;                          // goals and steps it has already put into words
  std::vector<Atom> refused;                             // states a helper said it cannot bring about
  int respondedTo = -1;                                  // the last turn it has responded to

  Mind(const scene::World& w, const std::vector<std::string>& agents, std::string me)
      : self(std::move(me)), beliefs(w, agents) {
    for (const auto& a : agents)
      if (a != self) {
        others.push_back(a);
        about.emplace(a, Beliefs(w, agents));
      }
  }

  // Everyone present believes it, and each believes the others believe it: an act's effect is
  // mutual among all who heard it, and all present hear every act.
  void learn(const Atom& a) {
    beliefs.believe(a);
    for (auto& [name, b] : about) b.believe(a);
  }
  void refute(const Query& q) {
    beliefs.refute(q);
    for (auto& [name, b] : about) b.refute(q);
  }
  const std::vector<Content>& agreedWith(const std::string& partner) const {
    static const std::vector<Content> kNone;
    auto it = agreed.find(partner);
    return it == agreed.end() ? kNone : it->second;
  }
};

}  // namespace animconv::dialogue
