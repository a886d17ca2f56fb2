#pragma once
// A small grammar of English for the planner's logical forms (§4.1): referring expressions
// (indefinite for the hearer-new, definite for the old, after Prince [32]), clauses from the
// predicates' frames, verb phrases from the action schemas, in the moods the dialogue acts
// need: do-support and inversion in questions, "not" after the auxiliary, "let's", the
// causative "get X made out".
#include "language/grammar.h"

namespace animconv::language::en {

class EnglishGrammar final : public Grammar {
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
  Tokens subject(const std::string& term, Mood mood, const std::string& modal, const std::string& verbConcept,
                 Tokens& verbGroup, const std::vector<Atom>& description, const std::map<std::string, std::string>& types,
                 const std::string& unit);
  Tokens verbWords(const std::string& conceptName, const std::string& form, bool particleTakesObject);
  Tokens amount(const std::string& number, const std::string& unit);
  Token personalPronoun(const std::string& agent, bool objectCase);
  Tokens adjectivesOf(const std::string& term, const Reference& ref, const std::vector<Atom>& description);
  Tokens modifiersOf(const std::string& term, const std::vector<Atom>& description,
                     const std::map<std::string, std::string>& types);
  bool singularAgreement(const std::string& term) const;
  Token thirdPerson(const std::string& agent, bool objectCase);
};

}  // namespace animconv::language::en
