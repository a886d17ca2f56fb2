#pragma once
// One agent's mind while the dialogue runs: its beliefs, its beliefs about the other, its
// goals (they change: a request makes a helper's goal, an accepted proposal a step's goal),
// the plan both have agreed, and its memory of what has been said. Both agents have one of
// these and run the same rules on it (agent.h): "two copies of an identical program having
// different knowledge of the world" (§1).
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
};

struct Mind {
  std::string self;
  std::string other;
  Beliefs beliefs;
  Beliefs aboutOther;            // what it believes the other believes
  std::vector<Goal> goals;       // the most recent last
  std::vector<Content> agreed;   // steps of the plan both accepted
  std::vector<Turn> heard;       // the dialogue so far, as this agent remembers it
  std::vector<Query> asked;      // questions it has put
  std::set<std::string> stated;  // goals and steps it has already put into words
  int respondedTo = -1;          // the last turn it has responded to

  Mind(const scene::World& w, const std::vector<std::string>& agents, std::string me, std::string you)
      : self(std::move(me)), other(std::move(you)), beliefs(w, agents), aboutOther(w, agents) {}

  // Both believe it, and each believes the other believes it (an act's mutual effect).
  void learn(const Atom& a) {
    beliefs.believe(a);
    aboutOther.believe(a);
  }
};

}  // namespace animconv::dialogue
