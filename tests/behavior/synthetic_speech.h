#pragma once
// Hand-made speech timelines for the behave tests: words with the annotations the say stage
// gives them, laid end to end with one stressed syllable each, so a test can place a
// nuclear stress exactly where it needs it (to force a foreshortening or an abort) or a
// bilabial on a frame. A word is given its duration (its syllable reads k-eh-k) or spelled as
// phonemes of one length (the lip, face and gaze tests).
#include <string>
#include <vector>

#include "speech/timeline.h"

namespace animconv::test {

struct SynWord {
  std::string text;
  std::string conceptName = {};          // "" for none
  std::string accent = {};               // "" for none
  std::string status = {};               // "" for none
  std::string semanticClass = "none";
  std::string info = "rheme";
  std::string referent = {};             // "" for none
  double duration = 0.28;
  std::vector<std::string> phonemes = {};  // spelled out: each lasts the timeline's phoneme length
};

// A word spelled as its phonemes, with an H* accent or none.
SynWord spelled(std::string text, std::vector<std::string> phonemes, bool accented = false);

struct SynPhrase {
  std::vector<SynWord> words;
  std::string boundary = "L-L%";
  double pauseAfter = 0.2;
};

struct SynTurn {
  std::string speaker, addressee;
  std::vector<SynPhrase> phrases;
  double gapBefore = 0.4;                // silence before the turn
  std::string act = {}, mood = {};       // none by default (asSpeakWritesIt gives them)
};

// The vowel of a word's one syllable starts this far into the word (a word given its duration).
inline constexpr double kVowelOffset = 0.35;

// The turns laid end to end from `start`; each phoneme of a spelled word lasts `phonemeLength`.
// Each word is one stressed syllable whose vowel is a spelled word's first vowel phoneme; an
// accent peaks 50 ms into the vowel, or at its middle if that comes sooner; a phrase's
// nucleus is its last accented word.
speech::Timeline makeTimeline(const std::vector<SynTurn>& turns, double start = 0, double phonemeLength = 0.08);

// The timeline with what speak writes besides the words (each turn's act, mood and WAV name),
// for a test that hands it to `animconv behave` through speech.json, which is read strictly.
speech::Timeline asSpeakWritesIt(speech::Timeline t);

// The paper's bank dialogue (§2.1) annotated as the say stage annotates it.
std::vector<SynTurn> bankDialogue();

// A two-turn exchange spelled as phonemes: a question by Gilbert, an answer by George with a
// within-turn pause.
speech::Timeline questionAndAnswer();

// Where a word is: the first word with this text in the given turn.
struct WordAt {
  int phrase = -1, word = -1;
  const speech::Word* w = nullptr;
};
WordAt findWord(const speech::Timeline& t, int turn, const std::string& text);

}  // namespace animconv::test
