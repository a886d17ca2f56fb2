#pragma once
// A small grammar of Italian for the planner's logical forms (§4.1), the same choices as the
// English one in Italian words: referring expressions by discourse status with the article of
// the noun's gender and number (articles.h), adjectives after the noun unless the lexicon says
// before, verbs agreeing with their subject, the subject dropped when the verb shows it
// (pro-drop), polar questions in the order of statements (only their tune marks them,
// intonation.cpp), "non" before the verb, clitic pronouns before it ("Mi aiuta"), causative
// "fare" + infinitive, "aspettare che" + subjunctive.
//
// Address is formal (Lei) between all agents: the bank's teller and customer are adults who
// do not know each other, in a service encounter. Lei takes the third person singular, its
// subjunctive as the imperative ("Faccia intestare"), "La"/"Le" as clitics and "Lei" after a
// preposition, written with the courtesy capital (docs/dialogue.md).
#include "language/grammar.h"
#include "language/it/articles.h"
#include "language/it/lexicon.h"

namespace animconv::language::it {

class ItalianGrammar final : public Grammar {
 public:
  using Grammar::Grammar;

  Tokens nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description = {},
                    const std::map<std::string, std::string>& types = {}, const std::string& unit = "") override;
  Tokens clause(const Atom& atom, Mood mood, const std::vector<Atom>& description = {},
                const std::map<std::string, std::string>& types = {}, const std::string& modal = "") override;
  Tokens verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal = "") override;
  Tokens request(const dialogue::Content& c) override;
  Tokens particle(Particle p) override;
  Tokens connective(Connective c) override;
  Tokens unknownAnswer() override;

 private:
  // Where a pronoun stands: as the subject, as a clitic before the finite verb, or after a
  // preposition (the stressed form).
  enum class Case { Subject, Clitic, Prepositional };
  // A referring phrase and the article it begins with, for contraction with a preposition.
  struct Phrase {
    Tokens tokens;
    std::string article;
  };

  Phrase referringPhrase(const std::string& term, const std::vector<Atom>& description,
                         const std::map<std::string, std::string>& types, const std::string& unit);
  Phrase amount(const std::string& number, const std::string& unit);
  Token agentPronoun(const std::string& agent, Case c);
  // The subject as said before the verb: nothing for the speaker and the addressee (the verb
  // says who), unless `keep` (a subjunctive, whose singular persons sound alike).
  Tokens subject(const std::string& term, bool keep, const std::vector<Atom>& description,
                 const std::map<std::string, std::string>& types, const std::string& unit);
  Tokens prepositionalPhrase(const std::string& role, const std::string& term, const std::vector<Atom>& description,
                             const std::map<std::string, std::string>& types, const std::string& unit);
  Tokens adjective(const std::string& conceptName, Gender g, bool plural, const std::string& referent,
                   const std::string& status);

  int person(const std::string& term) const;
  Gender genderOf(const std::string& term) const;
  // The concept's verb in a form: "present"/"subjunctive" by person, "verb" (the infinitive),
  // or "participle" agreeing with (gender, plural).
  Token verb(const std::string& conceptName, const std::string& form, int person, Gender g = Gender::Masculine,
             bool plural = false);
  // The grammar's own verbs (fare, potere, essere), function words.
  Token auxiliary(const std::string& infinitive, const std::string& form, int person);
  // The finite verb group: the clitic, "non", then a modal ("posso") and the infinitive, or
  // the verb in the mood's form; `verbIndex` is where the content verb ends up.
  Tokens verbGroup(const std::string& conceptName, Mood mood, const std::string& modal, int person,
                   const Tokens& clitic, size_t& verbIndex, bool subjunctive = false);
  // The causative "fare" that says `get` of a state made by another ("faccia intestare"),
  // in the mood's form, carrying get's concept.
  Tokens causative(Mood mood, const std::string& modal, int person, size_t& verbIndex);
  // The frame's prepositional roles: "a Lei per cinquanta dollari".
  Tokens roles(const std::vector<std::string>& roles, const Atom& atom, const std::string& unit,
               const std::vector<Atom>& description = {}, const std::map<std::string, std::string>& types = {});
  // A verb phrase with the verb in the person and form given: `subjunctive` for the clause
  // after "che" ("che Lei prelevi").
  Tokens verbPhraseAs(const dialogue::Content& c, Mood mood, const std::string& modal, int person, bool subjunctive);
};

}  // namespace animconv::language::it
