// Italian referring expressions: pronouns, names, articles with agreement, adjectives after
// the noun, amounts, and prepositions contracted with the article (italian_grammar.h).
#include <sstream>

#include "core/error.h"
#include "language/it/italian_grammar.h"
#include "language/it/numbers.h"

namespace animconv::language::it {

using scene::isNumber;

namespace {

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The English role names of predicate frames ("to", "for") in Italian.
std::string preposition(const std::string& role) {
  static const std::map<std::string, std::string> kPrepositions = {
      {"to", "a"}, {"for", "per"}, {"with", "con"}, {"from", "da"}, {"in", "in"},
      {"on", "su"}, {"of", "di"},  {"at", "a"},     {"by", "da"},   {"about", "su"}};
  auto it = kPrepositions.find(role);
  if (it == kPrepositions.end())
    throw Error("the Italian grammar has no preposition for the role '" + role + "'");
  return it->second;
}

// The regular agreement of an adjective or participle given in the masculine singular:
// -o: -a, -i, -e; -e: -e, -i, -i; anything else stays.
std::string agree(const std::string& form, Gender g, bool plural) {
  if (form.empty()) return form;
  std::string stem = form.substr(0, form.size() - 1);
  char last = form.back();
  if (last == 'o') return stem + (g == Gender::Feminine ? (plural ? "e" : "a") : (plural ? "i" : "o"));
  if (last == 'e') return plural ? stem + "i" : form;
  return form;
}

}  // namespace

int ItalianGrammar::person(const std::string& term) const {
  if (term == speaker_) return First;
  if (term == addressee_) return Third;  // Lei
  if (const scene::Agent* a = scene_.findAgent(term)) return a->pronoun == "they" ? ThirdPlural : Third;
  if (isNumber(term)) return term == "1" ? Third : ThirdPlural;
  return Third;
}

Gender ItalianGrammar::genderOf(const std::string& term) const {
  if (const scene::Agent* a = scene_.findAgent(term)) return a->pronoun == "she" ? Gender::Feminine : Gender::Masculine;
  if (const scene::Entity* e = world_.findEntity(term))
    return italianForms(world_, e->conceptName).form("gender") == "f" ? Gender::Feminine : Gender::Masculine;
  return Gender::Masculine;
}

// I and Lei: io/mi/me, Lei/La/Lei; an agent spoken of: its name, or lui/lei/loro while the
// discourse centres on it (Grammar::pronounFor).
Token ItalianGrammar::agentPronoun(const std::string& agent, Case c) {
  Token t;
  if (agent == speaker_) {
    t = word(c == Case::Subject ? "io" : c == Case::Clitic ? "mi" : "me", TokenKind::Pronoun, "io");
  } else if (agent == addressee_) {
    t = word(c == Case::Clitic ? "La" : "Lei", TokenKind::Pronoun, "Lei");
  } else {
    static const std::map<std::string, std::string> kStressed{{"he", "lui"}, {"she", "lei"}, {"they", "loro"}};
    const std::string pronoun = pronounFor(agent);
    t = pronoun.empty() ? word(agent, TokenKind::Content, agent) : word(kStressed.at(pronoun), TokenKind::Pronoun, pronoun);
    model_.currentThirdPersons.insert(agent);
  }
  t.word.referent = agent;
  t.word.status = "old";
  t.given = true;
  return t;
}

Tokens ItalianGrammar::nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description,
                                  const std::map<std::string, std::string>& types, const std::string& unit) {
  if (scene_.findAgent(term)) return {agentPronoun(term, objectCase ? Case::Prepositional : Case::Subject)};
  return referringPhrase(term, description, types, unit).tokens;
}

Tokens ItalianGrammar::subject(const std::string& term, bool keep, const std::vector<Atom>& description,
                               const std::map<std::string, std::string>& types, const std::string& unit) {
  if (term.empty()) return {};
  if (term == speaker_ || term == addressee_) return keep ? Tokens{agentPronoun(term, Case::Subject)} : Tokens{};
  return nounPhrase(term, false, description, types, unit);
}

// "cinquanta dollari", "un dollaro": number words and the unit's noun, whose article is the
// number one.
ItalianGrammar::Phrase ItalianGrammar::amount(const std::string& term, const std::string& unit) {
  if (unit.empty()) throw Error("cannot say the number " + term + " without a unit");
  const std::string key = term + " " + unit;
  const bool given = model_.amounts.count(key) > 0;
  const std::string status = given ? "old" : "discourse-new-hearer-old";
  const scene::LexicalForms& f = italianForms(world_, unit);
  const bool one = term == "1";
  Phrase out;
  std::string said = numberWords(term);
  if (one) said = articleFor(f.form("gender") == "f" ? Gender::Feminine : Gender::Masculine, false, false, f.form("noun"));
  for (const auto& w : splitWords(said.empty() ? term : said)) {
    Token t = word(w, TokenKind::Number);
    t.given = given;
    t.word.status = status;
    out.tokens.push_back(t);
  }
  Token noun = contentWord(one ? f.form("noun") : f.form("plural"), unit, f.form("noun"));
  noun.word.status = status;
  out.tokens.push_back(noun);
  model_.amounts.insert(key);
  model_.concepts.insert(unit);
  return out;
}

// An adjective agreeing with its noun; a form of several words ("in bianco") is one token
// each, the last carrying the concept.
Tokens ItalianGrammar::adjective(const std::string& conceptName, Gender g, bool plural, const std::string& referent,
                                 const std::string& status) {
  const scene::LexicalForms& f = italianForms(world_, conceptName);
  std::string form = f.form("adjective");
  if (f.form("invariable") != "true") {
    const std::string given = g == Gender::Feminine ? f.form(plural ? "femininePlural" : "feminine") : f.form(plural ? "plural" : "");
    form = given.empty() ? agree(form, g, plural) : given;
  }
  Tokens out;
  std::vector<std::string> words = splitWords(form);
  for (size_t i = 0; i + 1 < words.size(); ++i) out.push_back(word(words[i], TokenKind::Function, f.form("adjective")));
  Token t = contentWord(words.back(), conceptName, f.form("adjective"));
  if (!referent.empty()) t.word.referent = referent;
  t.word.status = status;
  out.push_back(t);
  model_.concepts.insert(conceptName);
  return out;
}

ItalianGrammar::Phrase ItalianGrammar::referringPhrase(const std::string& term, const std::vector<Atom>& description,
                                                       const std::map<std::string, std::string>& types,
                                                       const std::string& unit) {
  if (isNumber(term)) return amount(term, unit);
  const Reference ref = referenceTo(term, types);
  const scene::LexicalForms& f = italianForms(world_, ref.conceptName);
  const Gender g = f.form("gender") == "f" ? Gender::Feminine : Gender::Masculine;
  const std::string referent = ref.variable ? "" : term;
  Tokens before, after;
  if (!ref.definite)
    for (const Atom& a : description) {
      if (a.size() < 2 || a[1] != term) continue;
      const scene::Predicate& p = world_.predicate(a[0]);
      if (p.adjective.empty()) continue;
      Tokens adj = adjective(p.adjective, g, false, referent, ref.status);
      append(italianForms(world_, p.adjective).form("position") == "before" ? before : after, adj);
    }
  Token noun = contentWord(f.form("noun"), ref.conceptName, f.form("noun"));
  noun.given = ref.old || noun.given;
  noun.newReferent = !ref.variable && !ref.old;
  if (!ref.variable) noun.word.referent = term;
  noun.word.status = ref.status;
  Tokens head = before;
  head.push_back(noun);
  append(head, after);
  Phrase out;
  out.article = articleFor(g, false, ref.definite, head.front().word.text);
  if (isElided(out.article)) {
    // "l'assegno" is one word: Festival reads it as one token (docs/design/italian).
    head.front().word.text = out.article + head.front().word.text;
  } else {
    Token article = word(out.article);
    article.word.referent = noun.word.referent;
    article.word.status = ref.status;
    out.tokens.push_back(article);
  }
  append(out.tokens, head);
  mentioned(term, ref);
  if (!ref.definite)
    for (const Atom& a : description) {
      if (a.size() != 3 || a[1] != term) continue;
      const scene::Predicate& p = world_.predicate(a[0]);
      if (p.preposition.empty()) continue;
      append(out.tokens, prepositionalPhrase(p.preposition, a[2], description, types, p.unit));
    }
  return out;
}

// "per l'assegno", "all'assegno", "a Lei", "per me".
Tokens ItalianGrammar::prepositionalPhrase(const std::string& role, const std::string& term,
                                           const std::vector<Atom>& description,
                                           const std::map<std::string, std::string>& types, const std::string& unit) {
  const std::string prep = preposition(role);
  if (scene_.findAgent(term)) return {word(prep), agentPronoun(term, Case::Prepositional)};
  Phrase np = referringPhrase(term, description, types, unit);
  const std::string contracted = contractPreposition(prep, np.article);
  if (contracted.empty()) {
    Tokens out{word(prep)};
    append(out, np.tokens);
    return out;
  }
  // The article is the phrase's first token, or the elided prefix of its first word.
  Token& first = np.tokens.front();
  if (isElided(np.article)) first.word.text = contracted + first.word.text.substr(np.article.size());
  else first.word.text = contracted;
  first.word.lemma = prep + " " + np.article;
  return np.tokens;
}

}  // namespace animconv::language::it
