#include "scene/world.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "core/json_document.h"

namespace animconv::scene {

const char* toString(SemanticClass c) {
  switch (c) {
    case SemanticClass::Concrete: return "concrete";
    case SemanticClass::Abstract: return "abstract";
    case SemanticClass::Spatializeable: return "spatializeable";
    case SemanticClass::None: return "none";
  }
  return "none";
}

const Entity* World::findEntity(const std::string& id) const {
  for (const auto& e : entities)
    if (e.id == id) return &e;
  return nullptr;
}

const Mind& World::mind(const std::string& agent) const {
  for (const auto& m : minds)
    if (m.agent == agent) return m;
  throw Error("no mind for agent '" + agent + "'");
}

namespace {

bool isNumber(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

struct Names {
  std::set<std::string> agents;
  std::set<std::string> entities;
};

// An atom is [predicate, arg, ...]; each arg must name something the world knows.
Atom parseAtom(const JsonNode& node, const Names& names, const std::set<std::string>* variables) {
  if (!node.isArray() || node.size() == 0)
    node.fail("expected an atom: an array [predicate, argument, ...]");
  Atom atom;
  for (size_t i = 0; i < node.size(); ++i) {
    JsonNode arg = node.at(i);
    std::string s = arg.isNumber() ? arg.json().dump() : arg.asNonEmptyString();
    if (i > 0 && !isNumber(s)) {
      if (s[0] == '?') {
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

LexicalEntry parseLexicalEntry(const std::string& name, const JsonNode& node) {
  LexicalEntry e;
  e.conceptName = name;
  for (const auto& [key, value] : node.members()) {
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

}  // namespace

World parseWorld(const JsonNode& node, const std::vector<std::string>& agentNames) {
  node.allowOnly({"lexicon", "entities", "facts", "actions", "agents"});
  World w;
  Names names;
  names.agents.insert(agentNames.begin(), agentNames.end());

  for (const auto& [name, entry] : node["lexicon"].members())
    w.lexicon[name] = parseLexicalEntry(name, entry);

  auto requireConcept = [&](const JsonNode& n) {
    std::string c = n.asNonEmptyString();
    if (!w.lexicon.count(c)) n.fail("unknown concept '" + c + "'; add it to world.lexicon");
    return c;
  };

  if (auto list = node.find("entities")) {
    for (const auto& item : list->items()) {
      item.allowOnly({"id", "concept", "properties", "amount"});
      Entity e;
      e.id = item["id"].asNonEmptyString();
      if (names.entities.count(e.id) || names.agents.count(e.id))
        item["id"].fail("duplicate name '" + e.id + "'");
      names.entities.insert(e.id);
      e.conceptName = requireConcept(item["concept"]);
      if (auto props = item.find("properties"))
        for (const auto& p : props->items()) e.properties.push_back(requireConcept(p));
      if (auto amount = item.find("amount")) e.amount = amount->asNumber(0, 1e12);
      w.entities.push_back(std::move(e));
    }
  }

  w.facts = parseAtoms(node, "facts", names);

  if (auto list = node.find("actions")) {
    std::set<std::string> actionNames;
    for (const auto& item : list->items()) {
      item.allowOnly({"name", "concept", "parameters", "actor", "preconditions", "effects"});
      ActionSchema a;
      a.name = item["name"].asNonEmptyString();
      if (!actionNames.insert(a.name).second) item["name"].fail("duplicate action '" + a.name + "'");
      a.conceptName = requireConcept(item["concept"]);
      std::set<std::string> vars;
      for (const auto& p : item["parameters"].items()) {
        std::string v = p.asNonEmptyString();
        if (v[0] != '?') p.fail("expected a parameter name starting with '?'");
        if (!vars.insert(v).second) p.fail("duplicate parameter '" + v + "'");
        a.parameters.push_back(v);
      }
      a.actor = item["actor"].asNonEmptyString();
      if (!vars.count(a.actor)) item["actor"].fail("the actor must be one of the parameters");
      a.preconditions = parseAtoms(item, "preconditions", names, &vars);
      a.effects = parseAtoms(item, "effects", names, &vars);
      w.actions.push_back(std::move(a));
    }
  }

  JsonNode agents = node["agents"];
  for (const auto& [name, mindNode] : agents.members()) {
    if (!names.agents.count(name)) mindNode.fail("unknown agent '" + name + "'");
    mindNode.allowOnly({"goals", "beliefs", "beliefsAbout"});
    Mind m;
    m.agent = name;
    m.goals = parseAtoms(mindNode, "goals", names);
    m.beliefs = parseAtoms(mindNode, "beliefs", names);
    if (auto about = mindNode.find("beliefsAbout")) {
      for (const auto& [other, list] : about->members()) {
        if (!names.agents.count(other)) list.fail("unknown agent '" + other + "'");
        std::vector<Atom> atoms;
        for (const auto& item : list.items()) atoms.push_back(parseAtom(item, names, nullptr));
        m.beliefsAbout[other] = std::move(atoms);
      }
    }
    w.minds.push_back(std::move(m));
  }
  for (const auto& a : agentNames)
    if (!agents.has(a)) agents.fail("missing the mind of agent '" + a + "'");
  return w;
}

}  // namespace animconv::scene
