// Reading world (§4.1: the database of facts, the agents' goals and beliefs): every name an
// atom uses must be declared, so the planner never meets an unknown predicate or thing.
#include <algorithm>
#include <cctype>
#include <set>

#include "core/json_document.h"
#include "scene/world.h"

namespace animconv::scene {

namespace {

struct Names {
  std::set<std::string> agents;
  std::set<std::string> entities;
  const std::map<std::string, Predicate>* predicates = nullptr;
};

// An atom is [predicate, arg, ...]; the predicate must be declared with that many
// arguments and each argument must name something the world knows.
Atom parseAtom(const JsonNode& node, const Names& names, const std::set<std::string>* variables) {
  if (!node.isArray() || node.size() == 0)
    node.fail("expected an atom: an array [predicate, argument, ...]");
  Atom atom;
  for (size_t i = 0; i < node.size(); ++i) {
    JsonNode arg = node.at(i);
    std::string s = arg.isNumber() ? arg.json().dump() : arg.asNonEmptyString();
    if (i == 0) {
      auto it = names.predicates->find(s);
      if (it == names.predicates->end()) arg.fail("unknown predicate '" + s + "'; declare it in world.predicates");
      if (it->second.args.size() != node.size() - 1)
        node.fail("predicate '" + s + "' takes " + std::to_string(it->second.args.size()) + " arguments");
    } else if (!isNumber(s)) {
      if (isVariable(s)) {
        if (!variables) arg.fail("variable '" + s + "' outside an action schema");
        if (!variables->count(s)) arg.fail("unknown parameter '" + s + "' of this action");
      } else if (!names.agents.count(s) && !names.entities.count(s)) {
        arg.fail("unknown agent or entity '" + s + "'");
      }
    }
    atom.push_back(s);
  }
  return atom;
}

std::vector<Atom> parseAtoms(const JsonNode& parent, const std::string& key, const Names& names,
                             const std::set<std::string>* variables = nullptr) {
  std::vector<Atom> out;
  if (auto list = parent.find(key))
    for (const auto& item : list->items()) out.push_back(parseAtom(item, names, variables));
  return out;
}

// A language code names a section of the entry's words in that language ("it": {...}).
bool isLanguageCode(const std::string& key) {
  return key.size() == 2 && std::islower(static_cast<unsigned char>(key[0])) &&
         std::islower(static_cast<unsigned char>(key[1]));
}

// One language's words for a concept: strings, booleans and lists of strings (paradigms).
LexicalForms parseLexicalForms(const JsonNode& node) {
  if (!node.isObject()) node.fail("expected an object of the concept's words in this language");
  LexicalForms f;
  for (const auto& [key, value] : node.members()) {
    if (value.isArray()) {
      auto& list = f.paradigms[key];
      for (const auto& item : value.items()) list.push_back(item.asNonEmptyString());
    } else if (value.isBool()) {
      f.words[key] = value.asBool() ? "true" : "false";
    } else {
      f.words[key] = value.asNonEmptyString();
    }
  }
  return f;
}

LexicalEntry parseLexicalEntry(const std::string& name, const JsonNode& node) {
  static const std::vector<std::string> kForms = {"class", "noun", "plural", "verb", "third", "participle",
                                                  "particle", "adjective", "words"};
  LexicalEntry e;
  e.conceptName = name;
  for (const auto& [key, value] : node.members()) {
    if (isLanguageCode(key) && key != "en") {
      e.languages[key] = parseLexicalForms(value);
      continue;
    }
    if (std::find(kForms.begin(), kForms.end(), key) == kForms.end())
      value.fail("unknown field '" + key +
                 "'; expected class, noun, plural, verb, third, participle, particle, adjective, words (the English "
                 "forms) or a language code with the concept's words in that language (\"it\": {...})");
    if (key == "class") {
      std::string c = value.asEnum({"concrete", "abstract", "spatializeable", "none"});
      e.semanticClass = c == "concrete"         ? SemanticClass::Concrete
                        : c == "abstract"       ? SemanticClass::Abstract
                        : c == "spatializeable" ? SemanticClass::Spatializeable
                                                : SemanticClass::None;
    } else {
      e.forms[key] = value.asNonEmptyString();
    }
  }
  if (!node.has("class")) node.fail("missing required field 'class' (concrete, abstract, spatializeable or none)");
  return e;
}

// The grammar's own concepts: a world may give them other words or classes.
void addDialogueConcepts(std::map<std::string, LexicalEntry>& lexicon) {
  auto add = [&](const std::string& name, SemanticClass c, std::map<std::string, std::string> forms) {
    if (lexicon.count(name)) return;
    lexicon[name] = LexicalEntry{name, c, std::move(forms), {}};
  };
  add("help", SemanticClass::Abstract, {{"verb", "help"}});
  add("get", SemanticClass::None, {{"verb", "get"}});
  add("wait-for", SemanticClass::None, {{"verb", "wait"}, {"particle", "for"}});
}

// What a parse of the world reads against: the names declared so far, and the concept
// lookups the predicates, entities and actions make in the lexicon.
struct WorldParser {
  World& w;
  Names names;

  std::string requireConcept(const JsonNode& n, const char* form = nullptr) const {
    std::string c = n.asNonEmptyString();
    auto it = w.lexicon.find(c);
    if (it == w.lexicon.end()) n.fail("unknown concept '" + c + "'; add it to world.lexicon");
    if (form && it->second.form(form).empty())
      n.fail("concept '" + c + "' has no '" + form + "' form in world.lexicon");
    return c;
  }
  bool isArgumentType(const std::string& t) const {
    return t == "agent" || t == "number" || t == "thing" || w.lexicon.count(t);
  }
};

// The words of the world's concepts, with the grammar's own added (§4.1: text is generated
// from the database of facts, so every concept needs its words).
void parseLexicon(const JsonNode& node, World& w) {
  for (const auto& [name, entry] : node["lexicon"].members()) w.lexicon[name] = parseLexicalEntry(name, entry);
  addDialogueConcepts(w.lexicon);
}

// The things of the world, each an instance of a concept with a noun; names are unique
// among agents and entities.
void parseEntities(const JsonNode& node, WorldParser& p) {
  auto list = node.find("entities");
  if (!list) return;
  for (const auto& item : list->items()) {
    item.allowOnly({"id", "concept"});
    Entity e;
    e.id = item["id"].asNonEmptyString();
    if (p.names.entities.count(e.id) || p.names.agents.count(e.id)) item["id"].fail("duplicate name '" + e.id + "'");
    p.names.entities.insert(e.id);
    e.conceptName = p.requireConcept(item["concept"], "noun");
    p.w.entities.push_back(std::move(e));
  }
}

// A predicate of the database of facts (§4.1) with the words that say it: a verb (active or
// passive), an adjective, a preposition or a noun.
Predicate parsePredicate(const std::string& name, const JsonNode& p, const WorldParser& parser) {
  p.allowOnly({"args", "roles", "verb", "passive", "adjective", "preposition", "noun", "atLeast", "degree", "unit"});
  Predicate pr;
  pr.name = name;
  for (const auto& a : p["args"].items()) {
    std::string t = a.asNonEmptyString();
    if (!parser.isArgumentType(t)) a.fail("expected an argument type: agent, number, thing or a lexicon concept");
    pr.args.push_back(t);
  }
  for (const auto& r : p["roles"].items()) pr.roles.push_back(r.asNonEmptyString());
  if (pr.roles.size() != pr.args.size()) p["roles"].fail("expected one role per argument");
  if (auto v = p.find("verb")) pr.verb = parser.requireConcept(*v, "verb");
  if (auto a = p.find("adjective")) pr.adjective = parser.requireConcept(*a, "adjective");
  if (auto pp = p.find("preposition")) pr.preposition = pp->asNonEmptyString();
  if (auto n = p.find("noun")) pr.noun = parser.requireConcept(*n, "noun");
  pr.passive = p.getBool("passive", false);
  if (pr.passive && !pr.verb.empty() && parser.w.lexicon[pr.verb].form("participle").empty())
    p["passive"].fail("a passive predicate needs a verb with a 'participle' form");
  if (auto d = p.find("degree")) pr.degree = parser.requireConcept(*d, "words");
  if (auto u = p.find("unit")) pr.unit = parser.requireConcept(*u, "noun");
  if (pr.verb.empty() && pr.adjective.empty() && pr.preposition.empty() && pr.noun.empty())
    p.fail("a predicate needs a 'verb', an 'adjective', a 'preposition' or a 'noun' to be said");
  return pr;
}

// Every predicate first, then each `atLeast` link, which may name one declared later.
void parsePredicates(const JsonNode& node, WorldParser& parser) {
  World& w = parser.w;
  for (const auto& [name, p] : node["predicates"].members()) w.predicates[name] = parsePredicate(name, p, parser);
  for (const auto& [name, p] : node["predicates"].members()) {
    if (auto base = p.find("atLeast")) {
      std::string b = base->asNonEmptyString();
      if (!w.predicates.count(b) || w.predicates[b].args.size() != w.predicates[name].args.size())
        base->fail("expected a declared predicate with the same arguments");
      w.predicates[name].atLeast = b;
    }
  }
}

// An action schema "the way the world works" (§4.1): typed ?parameters, an actor among them,
// preconditions and effects over the parameters.
ActionSchema parseActionSchema(const JsonNode& item, const WorldParser& parser, std::set<std::string>& actionNames) {
  item.allowOnly({"name", "concept", "parameters", "roles", "actor", "preconditions", "effects"});
  ActionSchema a;
  a.name = item["name"].asNonEmptyString();
  if (!actionNames.insert(a.name).second) item["name"].fail("duplicate action '" + a.name + "'");
  a.conceptName = parser.requireConcept(item["concept"], "verb");
  std::set<std::string> vars;
  for (const auto& [v, type] : item["parameters"].members()) {
    if (!isVariable(v)) type.fail("expected a parameter name starting with '?'");
    std::string t = type.asNonEmptyString();
    if (!parser.isArgumentType(t)) type.fail("expected a parameter type: agent, number, thing or a lexicon concept");
    vars.insert(v);
    a.parameters.push_back(v);
    a.types[v] = t;
  }
  if (auto roles = item.find("roles"))
    for (const auto& [v, role] : roles->members()) {
      if (!vars.count(v)) role.fail("unknown parameter '" + v + "'");
      a.roles[v] = role.asNonEmptyString();
    }
  a.actor = item["actor"].asNonEmptyString();
  if (!vars.count(a.actor)) item["actor"].fail("the actor must be one of the parameters");
  if (a.types[a.actor] != "agent") item["actor"].fail("the actor must be a parameter of type 'agent'");
  a.roles[a.actor] = "subject";
  a.preconditions = parseAtoms(item, "preconditions", parser.names, &vars);
  a.effects = parseAtoms(item, "effects", parser.names, &vars);
  if (a.effects.empty()) item.fail("an action needs at least one effect");
  return a;
}

void parseActions(const JsonNode& node, WorldParser& parser) {
  auto list = node.find("actions");
  if (!list) return;
  std::set<std::string> actionNames;
  for (const auto& item : list->items()) parser.w.actions.push_back(parseActionSchema(item, parser, actionNames));
}

// An agent's goals and beliefs about the world, and its beliefs about the other agents (§4.1).
Mind parseMind(const std::string& name, const JsonNode& mindNode, const Names& names) {
  if (!names.agents.count(name)) mindNode.fail("unknown agent '" + name + "'");
  mindNode.allowOnly({"goals", "beliefs", "beliefsAbout"});
  Mind m;
  m.agent = name;
  m.goals = parseAtoms(mindNode, "goals", names);
  m.beliefs = parseAtoms(mindNode, "beliefs", names);
  if (auto about = mindNode.find("beliefsAbout")) {
    for (const auto& [other, list] : about->members()) {
      if (other == name) list.fail("expected another agent's name: '" + name + "' holds its own beliefs in 'beliefs'");
      if (!names.agents.count(other)) list.fail("expected the name of another agent in the scene, found '" + other + "'");
      std::vector<Atom> atoms;
      for (const auto& item : list.items()) atoms.push_back(parseAtom(item, names, nullptr));
      m.beliefsAbout[other] = std::move(atoms);
    }
  }
  return m;
}

// One mind per agent of the scene, in the scene's agent order whatever the JSON object's order.
void parseMinds(const JsonNode& node, const std::vector<std::string>& agentNames, WorldParser& parser) {
  JsonNode agents = node["agents"];
  for (const auto& [name, mindNode] : agents.members()) parser.w.minds.push_back(parseMind(name, mindNode, parser.names));
  for (const auto& a : agentNames)
    if (!agents.has(a)) agents.fail("missing the mind of agent '" + a + "'");
  std::sort(parser.w.minds.begin(), parser.w.minds.end(), [&](const Mind& x, const Mind& y) {
    return std::find(agentNames.begin(), agentNames.end(), x.agent) <
           std::find(agentNames.begin(), agentNames.end(), y.agent);
  });
}

}  // namespace

// In dependency order: concepts before the entities and predicates that name them, those
// before the facts, actions and minds whose atoms use them.
World parseWorld(const JsonNode& node, const std::vector<std::string>& agentNames) {
  node.allowOnly({"lexicon", "predicates", "entities", "facts", "common", "actions", "agents"});
  World w;
  WorldParser parser{w, {}};
  parser.names.agents.insert(agentNames.begin(), agentNames.end());
  parser.names.predicates = &w.predicates;
  parseLexicon(node, w);
  parseEntities(node, parser);
  parsePredicates(node, parser);
  w.facts = parseAtoms(node, "facts", parser.names);
  w.common = parseAtoms(node, "common", parser.names);
  parseActions(node, parser);
  parseMinds(node, agentNames, parser);
  return w;
}

}  // namespace animconv::scene
