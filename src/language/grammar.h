#pragma once
// What every language's grammar shares (§4.1): the tokens it makes, each knowing what it
// realizes so that information structure and intonation can be placed on it
// (information_structure.cpp, intonation.cpp), the discourse model, and the Grammar interface
// that each language (src/language/<code>/) implements; language/languages.h picks one.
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

void append(Tokens& out, const Tokens& more);
// Records on the verb at `verb` which tokens, [begin, end), are its NP object, for focus
// projection (information_structure.cpp).
void markObject(Tokens& out, size_t verb, size_t begin, size_t end);
// The index of a grammatical role among a predicate's roles; -1 when it has none.
int roleIndex(const std::vector<std::string>& roles, const std::string& role);
// A role that is said with a preposition: not subject or object, nor "-", which marks an
// argument the frame leaves unsaid (the payer of "the ticket paid with the card").
bool isPrepositionRole(const std::string& role);

// The words every language has for the acts' small parts (sentences.cpp).
enum class Particle { Yes, No, AllRight };
enum class Connective { And, AndThen };

// A grammar of one language (src/language/<code>/) for the planner's logical forms (§4.1).
// What the languages share is here: which referring expression a term gets by its discourse
// status (Prince [32]), what is given, and the tokens' marks that information structure and
// intonation read (information_structure.cpp, intonation.cpp); each language chooses the
// words, their order and their agreement.
class Grammar {
 public:
  Grammar(const scene::Scene& scene, DiscourseModel& model, std::string speaker, std::string addressee);
  virtual ~Grammar() = default;

  // A term: an agent, an entity, an amount, or a ?variable described by `description`.
  virtual Tokens nounPhrase(const std::string& term, bool objectCase, const std::vector<Atom>& description = {},
                            const std::map<std::string, std::string>& types = {}, const std::string& unit = "") = 0;
  // A clause saying atom; `modal` is "can", "will", "cannot" for Mood::Modal.
  virtual Tokens clause(const Atom& atom, Mood mood, const std::vector<Atom>& description = {},
                        const std::map<std::string, std::string>& types = {}, const std::string& modal = "") = 0;
  // Verb phrases of the logical forms (dialogue.h): achieve ("get fifty dollars"), do
  // ("withdraw fifty dollars for you"), help ("help me get ..."), with the mood's verb form.
  virtual Tokens verbPhrase(const dialogue::Content& c, Mood mood, const std::string& modal = "") = 0;
  // A request that the addressee do c, asked as a question ("will you help me get ...").
  virtual Tokens request(const dialogue::Content& c) = 0;
  // An answer particle or "all right": the Particle-kind token is the one that is accented.
  virtual Tokens particle(Particle p) = 0;
  // Joins the steps of a plan; the Connective-kind token carries the accent ("and THEN").
  virtual Tokens connective(Connective c) = 0;
  // The answer of an agent who does not know ("I do not know").
  virtual Tokens unknownAnswer() = 0;

  // The addressee named at the head of a turn ("Alice, ...").
  Token vocative();

  Token word(const std::string& text, TokenKind kind = TokenKind::Function, const std::string& lemma = "");
  const scene::World& world() const { return world_; }

 protected:
  Token contentWord(const std::string& text, const std::string& conceptName, const std::string& lemma);
  bool hearerKnows(const std::string& entity) const;
  bool isThirdPerson(const std::string& term) const;
  // The agent's pronoun (its scene `pronoun`: "he", "she", "they") when the discourse lets it be
  // referred back to by one; "" when it must be named.
  std::string pronounFor(const std::string& agent) const;
  // How the discourse refers to an entity or a variable, by its status (Prince [32]).
  struct Reference {
    std::string conceptName;
    bool variable = false;
    bool old = false;       // mentioned before in this dialogue
    bool definite = false;  // old, or known to the hearer before it
    std::string status;     // "old", "discourse-new-hearer-old", "hearer-new"
  };
  Reference referenceTo(const std::string& term, const std::map<std::string, std::string>& types) const;
  // Records that the phrase for `term` (a Reference's entity) has been said.
  void mentioned(const std::string& term, const Reference& r);

  const scene::Scene& scene_;
  const scene::World& world_;
  DiscourseModel& model_;
  std::string speaker_;
  std::string addressee_;
};

}  // namespace animconv::language
