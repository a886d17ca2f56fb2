#pragma once
// Symbolic gesture specification (§4.2): which words of a turn call for a gesture, and of
// which type. Representational gestures (iconic for concrete content, metaphoric for
// abstract, deictic for spatializeable) go with rhematic elements and hearer-new
// references whose concept is in the dictionary; beats go with such items when their
// content cannot be represented spatially, and with discourse-new definite references. At
// most one representational gesture is made per intonational phrase. A reference to an agent
// present who is neither the speaker nor the addressee (a third party) is spatializeable
// too: a deictic toward where that agent stands, in the gesturer's space, on the turn's first
// reference to them.
#include <map>
#include <string>
#include <vector>

#include "behavior/gesture_dictionary.h"
#include "speech/timeline.h"

namespace animconv::behavior {

struct GestureCall {
  std::string type;                      // iconic, metaphoric, deictic, beat
  std::string conceptName;
  int turn = 0, phrase = 0;
  std::vector<int> words;                // indices into the phrase's words
  int anchorWord = -1;                   // the word whose accented syllable times the stroke
  const GesturePrototype* prototype = nullptr;
  std::string rule;                      // the rule that called for it, for the trace and docs
};

// The rules, one function each.
std::string representationalType(const std::string& semanticClass);  // "" for none
bool callsForRepresentation(const speech::Word& w);   // hearer-new, or rhematic and accented; never old
bool isDiscourseNewDefinite(const speech::Word& w);   // "fifty dollars": new to the discourse only
bool isProminent(const speech::Word& w);              // accented or in focus

// `pointing`: for each other agent of the scene, the deictic toward them (gesture_pointing.h).
std::vector<GestureCall> specifyGestures(const speech::Turn& turn, const GestureDictionary& dictionary,
                                         const std::map<std::string, GesturePrototype>* pointing = nullptr);

// The instant the accented (or, for beats, the stressed) syllable's vowel begins.
double anchorVowel(const speech::Phrase& phrase, int word);

}  // namespace animconv::behavior
