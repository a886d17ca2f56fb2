#include <algorithm>

#include "core/error.h"
#include "language/grammar.h"

namespace animconv::language {

using scene::isVariable;

void append(Tokens& out, const Tokens& more) { out.insert(out.end(), more.begin(), more.end()); }

void markObject(Tokens& out, size_t verb, size_t begin, size_t end) {
  if (verb >= out.size() || begin >= end) return;
  out[verb].object = static_cast<int>(begin - verb);
  out[verb].objectEnd = static_cast<int>(end - verb);
}

int roleIndex(const std::vector<std::string>& roles, const std::string& role) {
  auto it = std::find(roles.begin(), roles.end(), role);
  return it == roles.end() ? -1 : static_cast<int>(it - roles.begin());
}

bool isPrepositionRole(const std::string& role) { return role != "subject" && role != "object" && role != "-"; }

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

// A name said to call the addressee: its own phrase, accented (intonation.cpp).
Token Grammar::vocative() {
  Token t = word(addressee_, TokenKind::Vocative, addressee_);
  t.word.referent = addressee_;
  t.word.status = "old";
  t.given = true;
  return t;
}

// Definite for what the hearer knows or the dialogue has mentioned, indefinite for the
// hearer-new (Prince [32]); a described ?variable is always new.
Grammar::Reference Grammar::referenceTo(const std::string& term, const std::map<std::string, std::string>& types) const {
  Reference r;
  r.variable = isVariable(term);
  if (r.variable) {
    auto it = types.find(term);
    if (it == types.end()) throw Error("no type for " + term);
    r.conceptName = it->second;
  } else {
    const scene::Entity* e = world_.findEntity(term);
    if (!e) throw Error("unknown entity '" + term + "'");
    r.conceptName = e->conceptName;
  }
  r.old = !r.variable && model_.referents.count(term);
  r.definite = r.old || (!r.variable && hearerKnows(term));
  r.status = r.old ? "old" : r.definite ? "discourse-new-hearer-old" : "hearer-new";
  return r;
}

void Grammar::mentioned(const std::string& term, const Reference& r) {
  model_.concepts.insert(r.conceptName);
  if (!r.variable) {
    model_.referents.insert(term);
    model_.currentReferents.insert(term);
  }
}

}  // namespace animconv::language
