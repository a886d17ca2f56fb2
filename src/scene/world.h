#pragma once
// The world the dialogue planner reasons about (§4.1): entities, facts, the predicates with
// the grammar frame that says them, action schemas with preconditions and effects (the plan
// library), each agent's goals and beliefs (including beliefs about the other agent), and the
// lexicon that gives each concept its words and semantic class (§4.2).
// It is data in the scene; no sentence of the dialogue is stored here (docs/dialogue.md).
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

// A concept's words in one language other than English: single forms ("noun": "assegno",
// "gender": "m"; a boolean is kept as "true"/"false") and paradigms ("present": the six persons).
// Which keys a language needs is the language's own business (src/language/<code>/).
struct LexicalForms {
  std::map<std::string, std::string> words;
  std::map<std::string, std::vector<std::string>> paradigms;
  std::string form(const std::string& key) const;  // "" when absent
  const std::vector<std::string>* paradigm(const std::string& key) const;  // null when absent
};

struct LexicalEntry {
  std::string conceptName;                   // "check"
  SemanticClass semanticClass = SemanticClass::None;
  std::map<std::string, std::string> forms;  // English: "noun": "check", "plural": "checks", "verb": ...
  std::map<std::string, LexicalForms> languages;  // by language code: "it" -> {"noun": "assegno", ...}
  std::string form(const std::string& key) const;  // "" when absent
  const LexicalForms* in(const std::string& language) const;  // null when the entry has no such section
};

struct Entity {
  std::string id;                            // "check1"
  std::string conceptName;                   // a lexicon concept: "check"
};

// A predicate with arguments: ["has", "George", "check1"]. Arguments are agent names,
// entity ids, numbers written as strings, or ?variables inside action schemas.
using Atom = std::vector<std::string>;
// Values for ?variables: {"?check": "check1"}.
using Binding = std::map<std::string, std::string>;

// How a predicate is said (the grammar's frame for it). `roles` gives each argument's
// grammatical role: "subject", "object", a preposition ("to", "for"), or "-" for an
// argument left unsaid.
//   verb:        "the account contains eighty dollars"  (a lexicon concept with a verb form)
//   passive:     the verb's participle: "the check made out to you for fifty dollars"
//   adjective:   a property said as a modifier: "a blank check"
//   preposition: a relation said as a modifier: "an account for the check"
// `atLeast` makes a comparison predicate: contains-at-least(a, n) holds when
// contains(a, m) with m >= n; `degree` is the concept that says it ("at least").
struct Predicate {
  std::string name;
  std::vector<std::string> args;             // argument types: "agent", a concept, "number"
  std::vector<std::string> roles;            // one per argument
  std::string verb;                          // concept
  std::string adjective;                     // concept
  std::string preposition;                   // a preposition word
  std::string noun;                          // concept said as "X is a teller"
  bool passive = false;
  std::string atLeast;                       // base predicate of a comparison
  std::string degree;                        // concept saying the comparison
  std::string unit;                          // concept of a numeric argument: "dollar"

  bool isModifier() const { return !adjective.empty() || !preposition.empty(); }
  bool isComparison() const { return !atLeast.empty(); }
};

struct ActionSchema {
  std::string name;                          // "withdraw"
  std::string conceptName;                   // the lexicon concept that names it
  std::vector<std::string> parameters;       // "?teller", "?customer", ...
  std::map<std::string, std::string> types;  // "?check": "check", "?teller": "agent"
  std::map<std::string, std::string> roles;  // "?teller": "subject", "?amount": "object", "?customer": "for"
  std::string actor;                         // the parameter that performs it
  std::vector<Atom> preconditions;
  std::vector<Atom> effects;
};

struct Mind {
  std::string agent;
  std::vector<Atom> goals;
  std::vector<Atom> beliefs;                               // about the world
  std::map<std::string, std::vector<Atom>> beliefsAbout;   // per other agent: what it believes they believe
};

struct World {
  std::vector<Entity> entities;
  std::vector<Atom> facts;                   // what is true (agents may not know it)
  std::vector<Atom> common;                  // what every agent believes, and believes every other believes
  std::map<std::string, Predicate> predicates;
  std::vector<ActionSchema> actions;         // the plan library
  std::vector<Mind> minds;                   // one per agent
  std::map<std::string, LexicalEntry> lexicon;

  const Entity* findEntity(const std::string& id) const;
  const Mind& mind(const std::string& agent) const;
  const Predicate& predicate(const std::string& name) const;  // throws Error when unknown
  const LexicalEntry& entry(const std::string& conceptName) const;  // throws Error when unknown
};

bool isVariable(const std::string& s);   // "?check"
bool isNumber(const std::string& s);     // "80"
// The atom with every bound ?variable replaced by its value; the predicate is left as it is.
Atom substitute(const Atom& a, const Binding& b);

// Validates references (agents, entities, concepts, predicates, parameters) with located errors.
World parseWorld(const JsonNode& node, const std::vector<std::string>& agentNames);

}  // namespace animconv::scene
