#pragma once
// A turn on its way from logical form to utterance: its words grouped into intonational
// phrases, each phrase with the part it plays in the turn. sayTurn builds it (sentences.cpp),
// assignInformationStructure marks theme/rheme and focus (information_structure.cpp),
// placeIntonation adds pitch accents, nuclear stress, boundary tones and pauses (intonation.cpp).
#include "language/grammar.h"

namespace animconv::language {

enum class PhraseRole {
  Vocative,      // "Alice,": the addressee called by name at the head of the turn
  Particle,      // "Yes", "No", "All right": a complete response of its own
  Continuation,  // a step the turn goes on from: "Get the check made out to you for fifty dollars"
  Connective,    // "and then" between steps (§4.8)
  Final,         // the last phrase of the turn
};

struct PhrasePlan {
  Tokens tokens;
  PhraseRole role = PhraseRole::Final;
};

struct TurnPlan {
  std::vector<PhrasePlan> phrases;
  std::string mood;  // "question", "statement", "command"
};

// What a language's tune does differently from the rules of intonation.cpp.
struct Prosody {
  // The nuclear accent of a yes/no question, in place of the focus accent, or "" to keep it.
  // English keeps H* before its H-H% rise; Italian, whose polar questions have the order of
  // statements, marks them with a low nucleus and the rise after it (L* H-H%), as in the
  // Italian ToBI descriptions of Grice, D'Imperio, Savino and Avesani (2005).
  std::string polarQuestionNucleus;
};

// `previous`: the turn before, or null for the first.
TurnPlan sayTurn(Grammar& g, const dialogue::Turn& t, const dialogue::Turn* previous);
void assignInformationStructure(TurnPlan& plan, const std::string& act, const DiscourseModel& model);
std::vector<IntonationalPhrase> placeIntonation(TurnPlan& plan, const Prosody& prosody = {});

}  // namespace animconv::language
