#pragma once
// A small grammar of English for the planner's logical forms (§4.1): referring expressions
// (indefinite for the hearer-new, definite for the old, after Prince [32]), clauses from the
// predicates' frames, verb phrases from the action schemas, in the moods the dialogue acts
// need. Each word comes out as a Token that knows what it realizes, so that information
// structure and intonation can be placed on it (information_structure.h, intonation.h).
#include <set>
#include <string>
#include <vector>

#include "dialogue/dialogue.h"
#include "language/utterances.h"
#include "scene/scene.h"

namespace animconv::language {

using scene::Atom;

enum class TokenKind { Function, Content, Pronoun, Particle, Connective, Number, Vocative };

struct Token {
  Word word;
  TokenKind kind = TokenKind::Function;
  bool given = false;         // what it realizes was already in the discourse
  bool bearer = true;         // carries its concept's accent (a phrasal verb's particle, not its verb)
  bool clausalVerb = false;   // a verb whose complement is a clause ("help", "wait for")
  int object = -1;            // for verbs: the token range [object, objectEnd) of their NP object
  int objectEnd = -1;
  bool newReferent = false;   // a referring word whose referent is mentioned here for the first time
};

using Tokens = std::vector<Token>;

// What has been said so far, for givenness and discourse status (Prince [32]).
struct DiscourseModel {
  std::set<std::string> concepts;
  std::set<std::string> referents;
  std::set<std::string> amounts;         // "50 dollar"
  std::set<std::string> previousReferents;  // entities the previous turn mentioned
  std::set<std::string> currentReferents;
  std::set<std::string> previousThirdPersons;  // agents the previous turn spoke of in the third person
  std::set<std::string> currentThirdPersons;
  void endTurn() {
    previousReferents = currentReferents;
    currentReferents.clear();
    previousThirdPersons = currentThirdPersons;
    currentThirdPersons.clear();
  }
};

enum class Mood { Declarative, Negative, Question, Imperative, Lets, Modal, Bare, Infinitive };

class Grammar {
 public:
  Grammar(const scene::Scene& scene, DiscourseModel& model, std::string speaker, std::string addressee);

  // A term: an agent, an entity, an amount, or a ?variable described by `description`.
  Tokens nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description = {},
                    const std::map<std::string, std::string>& types = {}, const std::string& unit = "");
  // A clause saying atom; `modal` is "can", "will", "cannot" for Mood::Modal.
  Tokens clause(const Atom& atom, Mood mood, const std::vector<Atom>& description = {},
                const std::map<std::string, std::string>& types = {}, const std::string& modal = "");
  // Verb phrases of the logical forms (dialogue.h): achieve ("get fifty dollars"), do
  // ("withdraw fifty dollars for you"), help ("help me get ..."), with the mood's verb form.
  Tokens verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal = "");

  // The addressee named at the head of a turn ("Alice, ...").
  Token vocative();

  Token word(const std::string& text, TokenKind kind = TokenKind::Function, const std::string& lemma = "");
  const scene::World& world() const { return world_; }

 private:
  Tokens subject(const std::string& term, Mood mood, const std::string& modal, const std::string& verbConcept,
                 Tokens& verbGroup, const std::vector<Atom>& description, const std::map<std::string, std::string>& types,
                 const std::string& unit);
  Tokens verbWords(const std::string& conceptName, const std::string& form, bool particleTakesObject);
  Token contentWord(const std::string& text, const std::string& conceptName, const std::string& lemma);
  bool hearerKnows(const std::string& entity) const;
  bool isThirdPerson(const std::string& term) const;
  std::string pronounFor(const std::string& agent) const;
  bool singularAgreement(const std::string& term) const;
  Token thirdPerson(const std::string& agent, bool objectCase);

  const scene::Scene& scene_;
  const scene::World& world_;
  DiscourseModel& model_;
  std::string speaker_;
  std::string addressee_;
};

}  // namespace animconv::language
