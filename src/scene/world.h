#pragma once
// The world the dialogue planner reasons about (§4.1): entities, facts, action schemas
// with preconditions and effects, each agent's goals and beliefs (including beliefs about
// the other agent), and the lexicon that gives each concept its words and semantic class.
// It is data in the scene; no sentence of the dialogue is stored here.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace animconv {
class JsonNode;
}

namespace animconv::scene {

// The paper's four readings of a concept's spatial content (§4.2).
enum class SemanticClass { Concrete, Abstract, Spatializeable, None };
const char* toString(SemanticClass c);

struct LexicalEntry {
  std::string conceptName;                      // "check"
  SemanticClass semanticClass = SemanticClass::None;
  std::map<std::string, std::string> forms;  // "noun": "check", "plural": "checks", ...
};

struct Entity {
  std::string id;                            // "check1"
  std::string conceptName;                      // a lexicon concept: "check"
  std::vector<std::string> properties;       // "blank"
  std::optional<double> amount;              // for quantities: 80 (dollars)
};

// A predicate with arguments: ["has", "George", "check1"]. Arguments are agent names,
// entity ids, numbers written as strings, or ?variables inside action schemas.
using Atom = std::vector<std::string>;

struct ActionSchema {
  std::string name;                          // "withdraw"
  std::string conceptName;                      // the lexicon concept that names it
  std::vector<std::string> parameters;       // "?actor", "?beneficiary", ...
  std::string actor;                         // the parameter that performs it
  std::vector<Atom> preconditions;
  std::vector<Atom> effects;
};

struct Mind {
  std::string agent;
  std::vector<Atom> goals;
  std::vector<Atom> beliefs;                               // about the world
  std::map<std::string, std::vector<Atom>> beliefsAbout;   // what it believes the other believes
};

struct World {
  std::vector<Entity> entities;
  std::vector<Atom> facts;                   // what is true (agents may not know it)
  std::vector<ActionSchema> actions;         // the plan library
  std::vector<Mind> minds;                   // one per agent
  std::map<std::string, LexicalEntry> lexicon;

  const Entity* findEntity(const std::string& id) const;
  const Mind& mind(const std::string& agent) const;
};

// Validates references (agents, entities, concepts, parameters) with located errors.
World parseWorld(const JsonNode& node, const std::vector<std::string>& agentNames);

}  // namespace animconv::scene
