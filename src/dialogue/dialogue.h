#pragma once
// Data contract plan -> say (dialogue.json): the turns of the planned conversation, each a
// dialogue act with its logical content, and the changes in the agents' minds that the acts
// and the agents' actions caused (§4.1). The text is not here: `animconv say` realizes it.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/world.h"

namespace animconv::dialogue {

using Json = nlohmann::json;
using scene::Atom;

// Logical content, a small tree. Kinds:
//   query     atoms (a conjunction) and `types` of its ?variables: "do you have a blank check"
//   answer    polarity, parts[0] the query, `binding` of its variables, `atoms` the evidence
//             ("the account contains eighty dollars"); `known` false for "I do not know"
//   achieve   agent brings about atoms[0]: "get fifty dollars", "get the check made out to you"
//   do        agent performs `action` with `arguments`: "withdraw fifty dollars for you"
//   help      agent helps: parts[0] an achieve
//   can       parts[0] a do (the agent can do it)
//   wait-for  agent waits for parts[0], the other's do
//   sequence  parts in order, "X and then Y"
//   cannot    parts[0] (a help or achieve) cannot be done
struct Content {
  std::string kind;
  std::string agent;
  std::vector<Atom> atoms;
  std::map<std::string, std::string> types;
  std::map<std::string, std::string> binding;
  std::string action;
  std::map<std::string, std::string> arguments;
  bool polarity = true;
  bool known = true;
  std::vector<Content> parts;
};

// What changed in a mind: "adopt-goal" (with `helping` when the goal is another's),
// "achieve-goal", "drop-goal", "perform" (an action done, between turns), "believe" (a
// belief an act gave the agent: afterTurn is that act's turn).
struct Event {
  int afterTurn = -1;          // -1: before the first turn
  std::string type;
  std::string agent;
  Atom atom;
  std::string action;
  std::map<std::string, std::string> arguments;
  std::string helping;
};

// Dialogue acts (§4.1): ask, answer, request, propose, accept, inform.
struct Turn {
  int index = 0;
  std::string speaker;
  std::string addressee;
  std::string act;
  Content content;
};

struct Dialogue {
  std::string scene;
  std::vector<Turn> turns;
  std::vector<Event> events;
  std::string outcome;         // "goals-achieved", "goal-abandoned"
};

void to_json(Json& j, const Content& c);
void from_json(const Json& j, Content& c);
void to_json(Json& j, const Event& e);
void from_json(const Json& j, Event& e);
void to_json(Json& j, const Turn& t);
void from_json(const Json& j, Turn& t);
void to_json(Json& j, const Dialogue& d);
void from_json(const Json& j, Dialogue& d);

void writeDialogue(const std::filesystem::path& path, const Dialogue& d);
Dialogue readDialogue(const std::filesystem::path& path);  // error names 'animconv plan'

}  // namespace animconv::dialogue
