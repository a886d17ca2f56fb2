#pragma once
// The paper's §2.1 fragment, checked on a real score of the bank scene: each behaviour of
// the paragraph is a function listing where it is missing (an empty list: it is there).
// The fragment is found from the dialogue's acts, not from stored sentences: Gilbert's
// questions, George's answers that open with "yes", and George's acceptance ("all right")
// that turns the floor over to Gilbert.
#include <string>
#include <vector>

#include "behavior/score.h"
#include "speech/timeline.h"

namespace animconv::test::fragment {

using Failures = std::vector<std::string>;

struct Fragment {
  std::string asker, replier;            // Gilbert, George
  std::vector<int> questions;            // the asker's questions
  std::vector<int> affirmatives;         // the replier's statements answering or accepting
  std::vector<int> turns;                // every turn of the fragment, first question to acceptance
  // The words of each "yes" and "all right" (turn, first word, last word; phrase 0).
  struct Affirmation {
    int turn, phrase, first, last;
  };
  std::vector<Affirmation> affirmations;
};

// The §2.1 fragment in a bank dialogue: from the teller's first question to the customer's
// acceptance of the teller's proposal.
Fragment findFragment(const speech::Timeline& t, const std::string& asker, const std::string& replier);

// "Every time [George] replies affirmatively ("yes"), or turns the floor over to Gilbert
// ("all right"), he nods his head, and raises his eyebrows."
Failures affirmationSignals(const Fragment& f, const speech::Timeline& t, const behavior::Score& s);

// "George and Gilbert look at each other when Gilbert asks a question": each gazes at the
// other for at least `minShare` of the question before its end, and both at its last accent.
Failures mutualGazeDuringQuestions(const Fragment& f, const speech::Timeline& t, const behavior::Score& s,
                                   double minShare = 0.5);

// "At the end of each question, Gilbert looks up slightly ... To mark the end of the
// questions, Gilbert raises his eyebrows."
Failures questionEnds(const Fragment& f, const speech::Timeline& t, const behavior::Score& s);

// "During the brief pause at the end of affirmative statements the speaker ... blinks": a
// blink that starts and ends on the pause (§2.4), after each of the statements' L-L% phrases.
Failures blinksAfterAffirmatives(const Fragment& f, const speech::Timeline& t, const behavior::Score& s);

// Accented words: every accent of a speaker with browRaiseOnAccent 1 carries AU1+AU2, and
// each speaker shows, besides the affirmations, at least `minNodded` accented words with a
// nod and at least one with both a nod and a brow raise.
Failures accentSignals(const Fragment& f, const speech::Timeline& t, const behavior::Score& s,
                       double askerBrowRaiseOnAccent, int minNodded = 2);

// Small queries on a score, shared with the tests.
bool browRaised(const behavior::AgentScore& a, double from, double to);   // AU1 and AU2 start in [from, to)
bool nodded(const behavior::AgentScore& a, double from, double to);       // a NOD starts in [from, to)
std::string gazeTargetAt(const behavior::AgentScore& a, double time);     // once the move is complete
double pauseEndAfter(const speech::Timeline& t, double phraseEnd);        // the pause that follows

}  // namespace animconv::test::fragment
