// Italian verb phrases from the action schemas and the logical forms (dialogue.h), and the
// request, particles and connectives of the acts (italian_grammar.h).
#include "core/error.h"
#include "language/it/italian_grammar.h"

namespace animconv::language::it {

Tokens ItalianGrammar::verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal) {
  Tokens out;
  int who = person(c.agent);
  if (mood == Mood::Modal) append(out, subject(c.agent, false, {}, {}, ""));
  if (mood == Mood::Imperative) who = person(addressee_);
  append(out, verbPhraseAs(c, mood, modal, who, false));
  return out;
}

Tokens ItalianGrammar::verbPhraseAs(const dialogue::Content& c, Mood mood, const std::string& modal, int who,
                                    bool subjunctive) {
  Tokens out;
  size_t verbIndex = 0;
  if (c.kind == "achieve") {
    const Atom& atom = c.atoms.at(0);
    const scene::Predicate& p = world_.predicate(atom[0]);
    const int objectRole = roleIndex(p.roles, "object");
    // Causative "fare": "faccia intestare l'assegno a Lei"; else "ottenere cinquanta dollari".
    if (p.passive) {
      append(out, causative(mood, modal, who, verbIndex));
      out.push_back(verb(p.verb, "verb", who));
    } else {
      append(out, verbGroup("get", mood, modal, who, {}, verbIndex, subjunctive));
    }
    const size_t objectBegin = out.size();
    if (objectRole >= 0) append(out, nounPhrase(atom[static_cast<size_t>(objectRole) + 1], true, {}, {}, p.unit));
    markObject(out, verbIndex, objectBegin, out.size());
    append(out, roles(p.roles, atom, p.unit));
    return out;
  }
  if (c.kind == "do") {
    const scene::ActionSchema* schema = nullptr;
    for (const auto& a : world_.actions)
      if (a.name == c.action) schema = &a;
    if (!schema) throw Error("unknown action '" + c.action + "'");
    std::string objectParam;
    for (const auto& param : schema->parameters) {
      auto role = schema->roles.find(param);
      if (role != schema->roles.end() && role->second == "object" && c.arguments.count(param)) objectParam = param;
    }
    const std::string object = objectParam.empty() ? "" : c.arguments.at(objectParam);
    const bool cliticObject = object == speaker_ || object == addressee_;
    Tokens clitic;
    if (!object.empty() && cliticObject) clitic.push_back(agentPronoun(object, Case::Clitic));
    append(out, verbGroup(schema->conceptName, mood, modal, who, clitic, verbIndex, subjunctive));
    const size_t objectBegin = out.size();
    if (!object.empty() && !cliticObject) append(out, nounPhrase(object, true, {}, {}, schema->types.at(objectParam)));
    markObject(out, verbIndex, objectBegin, out.size());
    for (const auto& param : schema->parameters) {
      auto role = schema->roles.find(param);
      if (role == schema->roles.end() || !isPrepositionRole(role->second) || !c.arguments.count(param)) continue;
      append(out, prepositionalPhrase(role->second, c.arguments.at(param), {}, {}, schema->types.at(param)));
    }
    return out;
  }
  if (c.kind == "help" || c.kind == "wait-for") {
    // "Mi aiuta a ottenere ...": the helped as a clitic, "a" + infinitive; "aspetto che Lei
    // prelevi ...": "che", the subject kept, the subjunctive.
    const dialogue::Content& inner = c.parts.at(0);
    const std::string complement = italianForms(world_, c.kind).form("complement");
    const bool thatClause = complement == "che";
    Tokens clitic;
    if (!thatClause && (inner.agent == speaker_ || inner.agent == addressee_))
      clitic.push_back(agentPronoun(inner.agent, Case::Clitic));
    Tokens group = verbGroup(c.kind, mood, modal, who, clitic, verbIndex, subjunctive);
    for (auto& t : group)
      if (t.kind == TokenKind::Content) t.clausalVerb = true;
    append(out, group);
    if (!thatClause && clitic.empty()) append(out, nounPhrase(inner.agent, true));
    if (!complement.empty()) out.push_back(word(complement));
    if (thatClause) {
      append(out, subject(inner.agent, true, {}, {}, ""));
      append(out, verbPhraseAs(inner, Mood::Declarative, "", person(inner.agent), true));
    } else {
      append(out, verbPhraseAs(inner, Mood::Bare, "", person(inner.agent), false));
    }
    return out;
  }
  throw Error("the Italian grammar cannot say a '" + c.kind + "' as a verb phrase");
}

// "Mi aiuta a ottenere cinquanta dollari?": the statement's words, asked by the tune alone.
Tokens ItalianGrammar::request(const dialogue::Content& c) {
  Tokens out = subject(c.agent, false, {}, {}, "");
  append(out, verbPhraseAs(c, Mood::Question, "", person(c.agent), false));
  return out;
}

Tokens ItalianGrammar::particle(Particle p) {
  switch (p) {
    case Particle::Yes: return {word("sì", TokenKind::Particle)};
    case Particle::No: return {word("no", TokenKind::Particle)};
    case Particle::AllRight: return {word("va", TokenKind::Function, "va bene"), word("bene", TokenKind::Particle, "va bene")};
  }
  return {};
}

// "e poi": the accent on "poi", as on English "then".
Tokens ItalianGrammar::connective(Connective c) {
  if (c == Connective::And) return {word("e")};
  return {word("e"), word("poi", TokenKind::Connective)};
}

Tokens ItalianGrammar::unknownAnswer() {
  return {word("non"), word("lo", TokenKind::Pronoun), word("so", TokenKind::Content, "sapere")};
}

}  // namespace animconv::language::it
