// English clauses from predicate frames: the subject with do-support, inversion and "not"
// by mood, the verb group, the object and the prepositional roles (english_grammar.h).
#include "language/en/english_grammar.h"

#include "core/error.h"

namespace animconv::language::en {

Tokens EnglishGrammar::verbWords(const std::string& conceptName, const std::string& form, bool particleTakesObject) {
  const scene::LexicalEntry& e = world_.entry(conceptName);
  std::string text = e.form(form).empty() ? e.form("verb") : e.form(form);
  Tokens out{contentWord(text, conceptName, e.form("verb"))};
  if (!e.form("particle").empty()) {
    Token particle = contentWord(e.form("particle"), conceptName, e.form("particle"));
    // A particle ending its verb group carries the stress ("made OUT"); one that governs
    // the object does not ("WAIT for you").
    out.front().bearer = particleTakesObject;
    particle.bearer = !particleTakesObject;
    out.push_back(particle);
  }
  model_.concepts.insert(conceptName);
  return out;
}

Tokens EnglishGrammar::subject(const std::string& term, Mood mood, const std::string& modal, const std::string& verbConcept,
                        Tokens& verbGroup, const std::vector<Atom>& description,
                        const std::map<std::string, std::string>& types, const std::string& unit) {
  Tokens out;
  bool third = singularAgreement(term);
  bool be = verbConcept.empty();
  auto beForm = [&] { return term == speaker_ ? "am" : third ? "is" : "are"; };
  auto doForm = [&] { return third ? "does" : "do"; };
  std::string finite = be ? beForm() : third ? "third" : "verb";
  switch (mood) {
    case Mood::Question: {
      out.push_back(word(be ? beForm() : doForm(), TokenKind::Function, be ? "be" : "do"));
      append(out, nounPhrase(term, false, description, types, unit));
      if (!be) verbGroup = verbWords(verbConcept, "verb", false);
      return out;
    }
    case Mood::Negative:
      append(out, nounPhrase(term, false, description, types, unit));
      out.push_back(word(be ? beForm() : doForm(), TokenKind::Function, be ? "be" : "do"));
      out.push_back(word("not"));
      if (!be) verbGroup = verbWords(verbConcept, "verb", false);
      return out;
    case Mood::Modal:
      append(out, nounPhrase(term, false, description, types, unit));
      out.push_back(word(modal));
      if (be) out.push_back(word("be"));
      else verbGroup = verbWords(verbConcept, "verb", false);
      return out;
    default:
      append(out, nounPhrase(term, false, description, types, unit));
      if (be) out.push_back(word(finite, TokenKind::Function, "be"));
      else verbGroup = verbWords(verbConcept, finite, false);
      return out;
  }
}

Tokens EnglishGrammar::clause(const Atom& atom, Mood mood, const std::vector<Atom>& description,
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
    if (!isPrepositionRole(p.roles[i])) continue;
    out.push_back(word(p.roles[i]));
    append(out, np(atom[i + 1]));
  }
  return out;
}

}  // namespace animconv::language::en
