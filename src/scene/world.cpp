#include "scene/world.h"

#include <cstdlib>

#include "core/error.h"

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

const LexicalForms* LexicalEntry::in(const std::string& language) const {
  auto it = languages.find(language);
  return it == languages.end() ? nullptr : &it->second;
}

std::string LexicalForms::form(const std::string& key) const {
  auto it = words.find(key);
  return it == words.end() ? std::string() : it->second;
}

const std::vector<std::string>* LexicalForms::paradigm(const std::string& key) const {
  auto it = paradigms.find(key);
  return it == paradigms.end() ? nullptr : &it->second;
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

}  // namespace animconv::scene
