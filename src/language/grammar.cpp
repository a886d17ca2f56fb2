#include "language/grammar.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "language/numbers.h"

namespace animconv::language {

using scene::isNumber;
using scene::isVariable;

Grammar::Grammar(const scene::Scene& scene, DiscourseModel& model, std::string speaker, std::string addressee)
    : scene_(scene), world_(scene.world), model_(model), speaker_(std::move(speaker)),
      addressee_(std::move(addressee)) {}

Token Grammar::word(const std::string& text, TokenKind kind, const std::string& lemma) {
  Token t;
  t.word.text = text;
  t.word.lemma = lemma.empty() ? text : lemma;
  t.kind = kind;
  return t;
}

Token Grammar::contentWord(const std::string& text, const std::string& conceptName, const std::string& lemma) {
  Token t = word(text, TokenKind::Content, lemma);
  t.word.conceptName = conceptName;
  t.word.semanticClass = scene::toString(world_.entry(conceptName).semanticClass);
  t.given = model_.concepts.count(conceptName) > 0;
  return t;
}

// An entity is hearer-old when the hearer believed something about it before the dialogue.
bool Grammar::hearerKnows(const std::string& entity) const {
  auto about = [&](const std::vector<Atom>& atoms) {
    for (const auto& a : atoms)
      if (std::find(a.begin() + 1, a.end(), entity) != a.end()) return true;
    return false;
  };
  return about(world_.common) || about(world_.mind(addressee_).beliefs);
}

bool Grammar::isThirdPerson(const std::string& term) const { return term != speaker_ && term != addressee_; }

// An agent spoken of is named at first, and again whenever the hearers could not tell whom a
// pronoun means; it is referred back to by its pronoun while it is in the centre of attention:
// the previous turn or this one spoke of it in the third person, and spoke of no other agent
// the same pronoun would fit (after Grosz, Joshi and Weinstein's centering). Empty: the name.
std::string Grammar::pronounFor(const std::string& agent) const {
  const scene::Agent* a = scene_.findAgent(agent);
  if (!a || a->pronoun.empty() || !isThirdPerson(agent)) return "";
  auto spokenOf = [&](const std::string& name) {
    return model_.previousThirdPersons.count(name) > 0 || model_.currentThirdPersons.count(name) > 0;
  };
  if (!spokenOf(agent)) return "";
  for (const auto& other : scene_.agents)
    if (other.name != agent && isThirdPerson(other.name) && other.pronoun == a->pronoun && spokenOf(other.name))
      return "";
  return a->pronoun;
}

// "does", "is" and a verb's third-person form go with a singular third person: a name, "he",
// "she", an entity, an amount; "they" takes the plural forms, as "I" and "you" do.
bool Grammar::singularAgreement(const std::string& term) const {
  return isThirdPerson(term) && pronounFor(term) != "they";
}

Token Grammar::thirdPerson(const std::string& agent, bool objectCase) {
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

// A name said to call the addressee: its own phrase, accented (intonation.cpp).
Token Grammar::vocative() {
  Token t = word(addressee_, TokenKind::Vocative, addressee_);
  t.word.referent = addressee_;
  t.word.status = "old";
  t.given = true;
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

void append(Tokens& out, const Tokens& more) { out.insert(out.end(), more.begin(), more.end()); }
}  // namespace

Tokens Grammar::nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description,
                           const std::map<std::string, std::string>& types, const std::string& unit) {
  Tokens out;
  // The speaker and the hearer: pronouns, always old; an agent spoken of: thirdPerson.
  if (scene_.findAgent(term)) {
    if (isThirdPerson(term)) {
      out.push_back(thirdPerson(term, objectCase));
      return out;
    }
    std::string text = term == speaker_ ? (objectCase ? "me" : "I") : "you";
    Token t = word(text, TokenKind::Pronoun, term == speaker_ ? "I" : "you");
    t.word.referent = term;
    t.word.status = "old";
    t.given = true;
    out.push_back(t);
    return out;
  }
  // An amount: hearer-old (everyone knows what fifty dollars is), discourse-new at first (§4.2).
  if (isNumber(term)) {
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
  // An entity or a described variable.
  std::string conceptName;
  bool variable = isVariable(term);
  if (variable) {
    auto it = types.find(term);
    if (it == types.end()) throw Error("no type for " + term);
    conceptName = it->second;
  } else {
    const scene::Entity* e = world_.findEntity(term);
    if (!e) throw Error("unknown entity '" + term + "'");
    conceptName = e->conceptName;
  }
  const scene::LexicalEntry& entry = world_.entry(conceptName);
  bool old = !variable && model_.referents.count(term);
  bool definite = old || (!variable && hearerKnows(term));
  std::string status = old ? "old" : definite ? "discourse-new-hearer-old" : "hearer-new";
  Tokens adjectives, modifiers;
  if (!definite) {
    for (const Atom& a : description) {
      if (a.size() < 2 || a[1] != term) continue;
      const scene::Predicate& p = world_.predicate(a[0]);
      if (!p.adjective.empty()) {
        const auto& adj = world_.entry(p.adjective);
        Token t = contentWord(adj.form("adjective"), p.adjective, adj.form("adjective"));
        t.word.referent = variable ? std::optional<std::string>() : term;
        t.word.status = status;
        adjectives.push_back(t);
        model_.concepts.insert(p.adjective);
      }
    }
  }
  Token noun = contentWord(entry.form("noun"), conceptName, entry.form("noun"));
  noun.given = old || noun.given;
  noun.newReferent = !variable && !old;
  if (!variable) noun.word.referent = term;
  noun.word.status = status;
  Tokens head = adjectives;
  head.push_back(noun);
  Token article = word(definite ? "the" : startsWithVowel(head.front().word.text) ? "an" : "a");
  article.word.referent = noun.word.referent;
  article.word.status = status;
  out.push_back(article);
  append(out, head);
  model_.concepts.insert(conceptName);
  if (!variable) {
    model_.referents.insert(term);
    model_.currentReferents.insert(term);
  }
  if (!definite) {
    for (const Atom& a : description) {
      if (a.size() != 3 || a[1] != term) continue;
      const scene::Predicate& p = world_.predicate(a[0]);
      if (p.preposition.empty()) continue;
      out.push_back(word(p.preposition));
      append(out, nounPhrase(a[2], true, description, types, p.unit));
    }
  }
  return out;
}

Tokens Grammar::verbWords(const std::string& conceptName, const std::string& form, bool particleTakesObject) {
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

Tokens Grammar::subject(const std::string& term, Mood mood, const std::string& modal, const std::string& verbConcept,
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

}  // namespace animconv::language
