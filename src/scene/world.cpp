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

std::string LexicalEntry::form(const std::string& key) const {
  auto it = forms.find(key);
  return it == forms.end() ? std::string() : it->second;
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

const Predicate& World::predicate(const std::string& name) const {
  auto it = predicates.find(name);
  if (it == predicates.end()) throw Error("unknown predicate '" + name + "'");
  return it->second;
}

const LexicalEntry& World::entry(const std::string& conceptName) const {
  auto it = lexicon.find(conceptName);
  if (it == lexicon.end()) throw Error("unknown concept '" + conceptName + "'");
  return it->second;
}

bool isVariable(const std::string& s) { return !s.empty() && s[0] == '?'; }

Atom substitute(const Atom& a, const Binding& b) {
  Atom out = a;
  for (size_t i = 1; i < out.size(); ++i)
    if (auto it = b.find(out[i]); it != b.end()) out[i] = it->second;
  return out;
}

bool isNumber(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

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

LexicalEntry parseLexicalEntry(const std::string& name, const JsonNode& node) {
  static const std::vector<std::string> kForms = {"class", "noun", "plural", "verb", "third", "participle",
                                                  "particle", "adjective", "words"};
  node.allowOnly(kForms);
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

// The grammar's own concepts: a world may give them other words or classes.
void addDialogueConcepts(std::map<std::string, LexicalEntry>& lexicon) {
  auto add = [&](const std::string& name, SemanticClass c, std::map<std::string, std::string> forms) {
    if (lexicon.count(name)) return;
    lexicon[name] = LexicalEntry{name, c, std::move(forms)};
  };
  add("help", SemanticClass::Abstract, {{"verb", "help"}});
  add("get", SemanticClass::None, {{"verb", "get"}});
  add("wait-for", SemanticClass::None, {{"verb", "wait"}, {"particle", "for"}});
}

}  // namespace

World parseWorld(const JsonNode& node, const std::vector<std::string>& agentNames) {
  node.allowOnly({"lexicon", "predicates", "entities", "facts", "common", "actions", "agents"});
  World w;
  Names names;
  names.agents.insert(agentNames.begin(), agentNames.end());
  names.predicates = &w.predicates;

  for (const auto& [name, entry] : node["lexicon"].members())
    w.lexicon[name] = parseLexicalEntry(name, entry);
  addDialogueConcepts(w.lexicon);

  auto requireConcept = [&](const JsonNode& n, const char* form = nullptr) {
    std::string c = n.asNonEmptyString();
    auto it = w.lexicon.find(c);
    if (it == w.lexicon.end()) n.fail("unknown concept '" + c + "'; add it to world.lexicon");
    if (form && it->second.form(form).empty())
      n.fail("concept '" + c + "' has no '" + form + "' form in world.lexicon");
    return c;
  };

  if (auto list = node.find("entities")) {
    for (const auto& item : list->items()) {
      item.allowOnly({"id", "concept"});
      Entity e;
      e.id = item["id"].asNonEmptyString();
      if (names.entities.count(e.id) || names.agents.count(e.id))
        item["id"].fail("duplicate name '" + e.id + "'");
      names.entities.insert(e.id);
      e.conceptName = requireConcept(item["concept"], "noun");
      w.entities.push_back(std::move(e));
    }
  }

  for (const auto& [name, p] : node["predicates"].members()) {
    p.allowOnly({"args", "roles", "verb", "passive", "adjective", "preposition", "noun", "atLeast", "degree", "unit"});
    Predicate pr;
    pr.name = name;
    for (const auto& a : p["args"].items()) {
      std::string t = a.asNonEmptyString();
      if (t != "agent" && t != "number" && t != "thing" && !w.lexicon.count(t))
        a.fail("expected an argument type: agent, number, thing or a lexicon concept");
      pr.args.push_back(t);
    }
    for (const auto& r : p["roles"].items()) pr.roles.push_back(r.asNonEmptyString());
    if (pr.roles.size() != pr.args.size()) p["roles"].fail("expected one role per argument");
    if (auto v = p.find("verb")) pr.verb = requireConcept(*v, "verb");
    if (auto a = p.find("adjective")) pr.adjective = requireConcept(*a, "adjective");
    if (auto pp = p.find("preposition")) pr.preposition = pp->asNonEmptyString();
    if (auto n = p.find("noun")) pr.noun = requireConcept(*n, "noun");
    pr.passive = p.getBool("passive", false);
    if (pr.passive && !pr.verb.empty() && w.lexicon[pr.verb].form("participle").empty())
      p["passive"].fail("a passive predicate needs a verb with a 'participle' form");
    if (auto d = p.find("degree")) pr.degree = requireConcept(*d, "words");
    if (auto u = p.find("unit")) pr.unit = requireConcept(*u, "noun");
    if (pr.verb.empty() && pr.adjective.empty() && pr.preposition.empty() && pr.noun.empty())
      p.fail("a predicate needs a 'verb', an 'adjective', a 'preposition' or a 'noun' to be said");
    w.predicates[name] = std::move(pr);
  }
  for (const auto& [name, p] : node["predicates"].members()) {
    if (auto base = p.find("atLeast")) {
      std::string b = base->asNonEmptyString();
      if (!w.predicates.count(b) || w.predicates[b].args.size() != w.predicates[name].args.size())
        base->fail("expected a declared predicate with the same arguments");
      w.predicates[name].atLeast = b;
    }
  }

  w.facts = parseAtoms(node, "facts", names);
  w.common = parseAtoms(node, "common", names);

  if (auto list = node.find("actions")) {
    std::set<std::string> actionNames;
    for (const auto& item : list->items()) {
      item.allowOnly({"name", "concept", "parameters", "roles", "actor", "preconditions", "effects"});
      ActionSchema a;
      a.name = item["name"].asNonEmptyString();
      if (!actionNames.insert(a.name).second) item["name"].fail("duplicate action '" + a.name + "'");
      a.conceptName = requireConcept(item["concept"], "verb");
      std::set<std::string> vars;
      for (const auto& [v, type] : item["parameters"].members()) {
        if (!isVariable(v)) type.fail("expected a parameter name starting with '?'");
        std::string t = type.asNonEmptyString();
        if (t != "agent" && t != "number" && t != "thing" && !w.lexicon.count(t))
          type.fail("expected a parameter type: agent, number, thing or a lexicon concept");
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
      a.preconditions = parseAtoms(item, "preconditions", names, &vars);
      a.effects = parseAtoms(item, "effects", names, &vars);
      if (a.effects.empty()) item.fail("an action needs at least one effect");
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
        if (other == name) list.fail("expected another agent's name: '" + name + "' holds its own beliefs in 'beliefs'");
        if (!names.agents.count(other)) list.fail("expected the name of another agent in the scene, found '" + other + "'");
        std::vector<Atom> atoms;
        for (const auto& item : list.items()) atoms.push_back(parseAtom(item, names, nullptr));
        m.beliefsAbout[other] = std::move(atoms);
      }
    }
    w.minds.push_back(std::move(m));
  }
  for (const auto& a : agentNames)
    if (!agents.has(a)) agents.fail("missing the mind of agent '" + a + "'");
  // Minds in the scene's agent order, whatever the JSON object's order.
  std::sort(w.minds.begin(), w.minds.end(), [&](const Mind& x, const Mind& y) {
    return std::find(agentNames.begin(), agentNames.end(), x.agent) <
           std::find(agentNames.begin(), agentNames.end(), y.agent);
  });
  return w;
}

}  // namespace animconv::scene
