// English verb phrases from the action schemas and the logical forms (dialogue.h), and the
// request, particles and connectives of the acts (english_grammar.h).
#include "core/error.h"
#include "language/en/english_grammar.h"

namespace animconv::language::en {

Tokens EnglishGrammar::verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal) {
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
      if (!isPrepositionRole(p.roles[i])) continue;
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
      if (role == schema->roles.end() || !isPrepositionRole(role->second) || !c.arguments.count(param)) continue;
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

// "will you help me get fifty dollars"
Tokens EnglishGrammar::request(const dialogue::Content& c) {
  Tokens words = {word("will")};
  append(words, nounPhrase(c.agent, false));
  append(words, verbPhrase(c, Mood::Bare));
  return words;
}

Tokens EnglishGrammar::particle(Particle p) {
  switch (p) {
    case Particle::Yes: return {word("yes", TokenKind::Particle)};
    case Particle::No: return {word("no", TokenKind::Particle)};
    case Particle::AllRight: return {word("all", TokenKind::Function, "all right"), word("right", TokenKind::Particle, "all right")};
  }
  return {};
}

Tokens EnglishGrammar::connective(Connective c) {
  if (c == Connective::And) return {word("and")};
  return {word("and"), word("then", TokenKind::Connective)};
}

Tokens EnglishGrammar::unknownAnswer() {
  return {word("I", TokenKind::Pronoun), word("do"), word("not"), word("know", TokenKind::Content)};
}

}  // namespace animconv::language::en
