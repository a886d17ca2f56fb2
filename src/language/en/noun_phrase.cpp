// English referring expressions: pronouns, names, articles, amounts (english_grammar.h).
#include "language/en/english_grammar.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "language/en/numbers.h"

namespace animconv::language::en {

using scene::isNumber;
using scene::isVariable;

// "does", "is" and a verb's third-person form go with a singular third person: a name, "he",
// "she", an entity, an amount; "they" takes the plural forms, as "I" and "you" do.
bool EnglishGrammar::singularAgreement(const std::string& term) const {
  return isThirdPerson(term) && pronounFor(term) != "they";
}

Token EnglishGrammar::thirdPerson(const std::string& agent, bool objectCase) {
  static const std::map<std::string, std::string> kObjectCase{{"he", "him"}, {"she", "her"}, {"they", "them"}};
  const std::string pronoun = pronounFor(agent);
  Token t = pronoun.empty() ? word(agent, TokenKind::Content, agent)
                            : word(objectCase ? kObjectCase.at(pronoun) : pronoun, TokenKind::Pronoun, pronoun);
  t.word.referent = agent;
  t.word.status = "old";
  t.given = true;
  model_.currentThirdPersons.insert(agent);
  return t;
}

namespace {
bool startsWithVowel(const std::string& s) {
  return !s.empty() && std::string("aeiouAEIOU").find(s[0]) != std::string::npos;
}

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
}  // namespace

// The speaker and the hearer: "I"/"me" and "you", always old.
Token EnglishGrammar::personalPronoun(const std::string& agent, bool objectCase) {
  std::string text = agent == speaker_ ? (objectCase ? "me" : "I") : "you";
  Token t = word(text, TokenKind::Pronoun, agent == speaker_ ? "I" : "you");
  t.word.referent = agent;
  t.word.status = "old";
  t.given = true;
  return t;
}

// A new referent's properties said before its noun: "a BLANK check".
Tokens EnglishGrammar::adjectivesOf(const std::string& term, const Reference& ref, const std::vector<Atom>& description) {
  Tokens out;
  for (const Atom& a : description) {
    if (a.size() < 2 || a[1] != term) continue;
    const scene::Predicate& p = world_.predicate(a[0]);
    if (p.adjective.empty()) continue;
    const auto& adj = world_.entry(p.adjective);
    Token t = contentWord(adj.form("adjective"), p.adjective, adj.form("adjective"));
    t.word.referent = ref.variable ? std::optional<std::string>() : term;
    t.word.status = ref.status;
    out.push_back(t);
    model_.concepts.insert(p.adjective);
  }
  return out;
}

// A new referent's relations said after its noun: "an account FOR THE CHECK".
Tokens EnglishGrammar::modifiersOf(const std::string& term, const std::vector<Atom>& description,
                                   const std::map<std::string, std::string>& types) {
  Tokens out;
  for (const Atom& a : description) {
    if (a.size() != 3 || a[1] != term) continue;
    const scene::Predicate& p = world_.predicate(a[0]);
    if (p.preposition.empty()) continue;
    out.push_back(word(p.preposition));
    append(out, nounPhrase(a[2], true, description, types, p.unit));
  }
  return out;
}

Tokens EnglishGrammar::nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description,
                                  const std::map<std::string, std::string>& types, const std::string& unit) {
  // The speaker and the hearer: pronouns; an agent spoken of: thirdPerson.
  if (scene_.findAgent(term)) return {isThirdPerson(term) ? thirdPerson(term, objectCase) : personalPronoun(term, objectCase)};
  // An amount: hearer-old (everyone knows what fifty dollars is), discourse-new at first (§4.2).
  if (isNumber(term)) return amount(term, unit);
  // An entity or a described variable: the article by its status, its description if it is new.
  const Reference ref = referenceTo(term, types);
  const scene::LexicalEntry& entry = world_.entry(ref.conceptName);
  Tokens head = ref.definite ? Tokens{} : adjectivesOf(term, ref, description);
  Token noun = contentWord(entry.form("noun"), ref.conceptName, entry.form("noun"));
  noun.given = ref.old || noun.given;
  noun.newReferent = !ref.variable && !ref.old;
  if (!ref.variable) noun.word.referent = term;
  noun.word.status = ref.status;
  head.push_back(noun);
  Token article = word(ref.definite ? "the" : startsWithVowel(head.front().word.text) ? "an" : "a");
  article.word.referent = noun.word.referent;
  article.word.status = ref.status;
  Tokens out{article};
  append(out, head);
  mentioned(term, ref);
  if (!ref.definite) append(out, modifiersOf(term, description, types));
  return out;
}

// "fifty dollars": number words and the unit's noun, plural unless the number is one.
Tokens EnglishGrammar::amount(const std::string& term, const std::string& unit) {
  Tokens out;
  if (unit.empty()) throw Error("cannot say the number " + term + " without a unit");
  std::string key = term + " " + unit;
  bool given = model_.amounts.count(key) > 0;
  std::string status = given ? "old" : "discourse-new-hearer-old";
  std::string said = numberWords(term);
  for (const auto& w : splitWords(said.empty() ? term : said)) {
    Token t = word(w, TokenKind::Number);
    t.given = given;
    t.word.status = status;
    out.push_back(t);
  }
  const scene::LexicalEntry& e = world_.entry(unit);
  bool one = term == "1";
  std::string noun = one || e.form("plural").empty() ? e.form("noun") : e.form("plural");
  Token t = contentWord(noun, unit, e.form("noun"));
  t.word.status = status;
  out.push_back(t);
  model_.amounts.insert(key);
  model_.concepts.insert(unit);
  return out;
}

}  // namespace animconv::language::en
