// Clauses from predicate frames and verb phrases from action schemas (grammar.h).
#include <algorithm>

#include "core/error.h"
#include "language/grammar.h"

namespace animconv::language {

namespace {

void append(Tokens& out, const Tokens& more) { out.insert(out.end(), more.begin(), more.end()); }

// Records on the verb which tokens are its NP object, for focus projection.
void markObject(Tokens& out, size_t verb, size_t begin, size_t end) {
  if (verb >= out.size() || begin >= end) return;
  out[verb].object = static_cast<int>(begin - verb);
  out[verb].objectEnd = static_cast<int>(end - verb);
}

int roleIndex(const std::vector<std::string>& roles, const std::string& role) {
  auto it = std::find(roles.begin(), roles.end(), role);
  return it == roles.end() ? -1 : static_cast<int>(it - roles.begin());
}

// "-" marks an argument the frame leaves unsaid (the payer of "the ticket paid with the card").
bool isPreposition(const std::string& role) { return role != "subject" && role != "object" && role != "-"; }

}  // namespace

Tokens Grammar::clause(const Atom& atom, Mood mood, const std::vector<Atom>& description,
                       const std::map<std::string, std::string>& types, const std::string& modal) {
  const scene::Predicate& p = world_.predicate(atom[0]);
  auto arg = [&](const std::string& role) {
    int i = roleIndex(p.roles, role);
    return i < 0 ? std::string() : atom[i + 1];
  };
  auto np = [&](const std::string& term) { return nounPhrase(term, true, description, types, p.unit); };
  Tokens out, verbGroup;
  if (!p.verb.empty() && !p.passive) {
    out = subject(arg("subject"), mood, modal, p.verb, verbGroup, description, types, p.unit);
    size_t verb = out.size();
    append(out, verbGroup);
    size_t objectBegin = out.size();
    if (!p.degree.empty()) {
      auto words = world_.entry(p.degree).form("words");
      size_t space = words.rfind(' ');
      if (space != std::string::npos) out.push_back(word(words.substr(0, space)));
      Token last = contentWord(words.substr(space == std::string::npos ? 0 : space + 1), p.degree, "");
      out.push_back(last);
      model_.concepts.insert(p.degree);
    }
    if (!arg("object").empty()) append(out, np(arg("object")));
    markObject(out, verb, objectBegin, out.size());
  } else if (p.passive) {
    out = subject(arg("object"), mood, modal, "", verbGroup, description, types, p.unit);
    append(out, verbWords(p.verb, "participle", false));
  } else {
    out = subject(arg("subject"), mood, modal, "", verbGroup, description, types, p.unit);
    if (!p.adjective.empty()) {
      const auto& e = world_.entry(p.adjective);
      out.push_back(contentWord(e.form("adjective"), p.adjective, e.form("adjective")));
      model_.concepts.insert(p.adjective);
    } else if (!p.noun.empty()) {
      const auto& e = world_.entry(p.noun);
      out.push_back(word("a"));
      out.push_back(contentWord(e.form("noun"), p.noun, e.form("noun")));
      model_.concepts.insert(p.noun);
    } else {
      out.push_back(word(p.preposition));
      append(out, np(atom[2]));
      return out;
    }
  }
  for (size_t i = 0; i < p.roles.size(); ++i) {
    if (!isPreposition(p.roles[i])) continue;
    out.push_back(word(p.roles[i]));
    append(out, np(atom[i + 1]));
  }
  return out;
}

Tokens Grammar::verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal) {
  Tokens out;
  if (mood == Mood::Lets) out.push_back(word("let's", TokenKind::Function, "let us"));
  if (mood == Mood::Infinitive) out.push_back(word("to"));
  if (mood == Mood::Modal) {
    append(out, nounPhrase(c.agent, false));
    out.push_back(word(modal));
  }
  if (c.kind == "achieve") {
    const Atom& atom = c.atoms.at(0);
    const scene::Predicate& p = world_.predicate(atom[0]);
    auto np = [&](const std::string& term) { return nounPhrase(term, true, {}, {}, p.unit); };
    size_t verb = out.size();
    append(out, verbWords("get", "verb", false));
    size_t objectBegin = out.size();
    int objectRole = roleIndex(p.roles, "object");
    if (p.passive) {
      // Causative "get": "get the check made out to you for fifty dollars".
      if (objectRole >= 0) append(out, np(atom[objectRole + 1]));
      markObject(out, verb, objectBegin, out.size());
      append(out, verbWords(p.verb, "participle", false));
    } else {
      // "get" brings about a state of having: "get fifty dollars".
      if (objectRole >= 0) append(out, np(atom[objectRole + 1]));
      markObject(out, verb, objectBegin, out.size());
    }
    for (size_t i = 0; i < p.roles.size(); ++i) {
      if (!isPreposition(p.roles[i])) continue;
      out.push_back(word(p.roles[i]));
      append(out, np(atom[i + 1]));
    }
    return out;
  }
  if (c.kind == "do") {
    const scene::ActionSchema* schema = nullptr;
    for (const auto& a : world_.actions)
      if (a.name == c.action) schema = &a;
    if (!schema) throw Error("unknown action '" + c.action + "'");
    auto np = [&](const std::string& param) {
      auto type = schema->types.at(param);
      return nounPhrase(c.arguments.at(param), true, {}, {}, type);
    };
    size_t verb = out.size();
    append(out, verbWords(schema->conceptName, "verb", false));
    size_t objectBegin = out.size();
    for (const auto& param : schema->parameters) {
      auto role = schema->roles.find(param);
      if (role != schema->roles.end() && role->second == "object" && c.arguments.count(param)) append(out, np(param));
    }
    markObject(out, verb, objectBegin, out.size());
    for (const auto& param : schema->parameters) {
      auto role = schema->roles.find(param);
      if (role == schema->roles.end() || !isPreposition(role->second) || !c.arguments.count(param)) continue;
      out.push_back(word(role->second));
      append(out, np(param));
    }
    return out;
  }
  if (c.kind == "help" || c.kind == "wait-for") {
    const dialogue::Content& inner = c.parts.at(0);
    bool help = c.kind == "help";
    Tokens verb = verbWords(c.kind, "verb", !help);
    for (auto& t : verb) t.clausalVerb = true;
    append(out, verb);
    append(out, nounPhrase(inner.agent, true));
    append(out, verbPhrase(inner, help ? Mood::Bare : Mood::Infinitive));
    return out;
  }
  throw Error("the grammar cannot say a '" + c.kind + "' as a verb phrase");
}

}  // namespace animconv::language
