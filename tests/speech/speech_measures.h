#pragma once
// Measurements of spoken turns shared by the speech tests: how a turn ends (rising or
// falling) and how high each word's F0 peak is, taken from the audio with the pitch tracker.
#include <string>
#include <vector>

#include "language/utterances.h"
#include "pitch_tracker.h"
#include "speech/timeline.h"

namespace animconv::test {

struct TurnEnding {
  double endMedian = 0;     // median F0 over the last 200 ms of voicing
  double finalMedian = 0;   // median F0 over the last 50 ms of voicing: where the turn lands
  double bodyMedian = 0;    // median F0 of the turn before its last 300 ms
  // A question rises: ratio() >= 1.10. A statement falls: finalRatio() <= 0.90 (its L-L% lands
  // below the turn; measured over the last 50 ms because a nucleus on the last syllable puts
  // the accent's peak and the fall inside the last 200 ms).
  double ratio() const { return bodyMedian > 0 ? endMedian / bodyMedian : 0; }
  double finalRatio() const { return bodyMedian > 0 ? finalMedian / bodyMedian : 0; }
};
TurnEnding turnEnding(const std::vector<PitchFrame>& track, const speech::Turn& turn);

// How a phrase ends against its nucleus: the median F0 of the last 60 ms of the phrase's
// voicing over the median of the nucleus's accented syllable. A rise after the nucleus (a
// polar question's L* H-H%) is above 1, the fall of a statement's H* L-L% below.
struct NuclearEnding {
  double nucleusMedian = 0, finalMedian = 0;
  double ratio() const { return nucleusMedian > 0 ? finalMedian / nucleusMedian : 0; }
};
NuclearEnding nuclearEnding(const std::vector<PitchFrame>& track, const speech::Phrase& phrase);

// The F0 peak of a word, from the audio.
double wordPeak(const std::vector<PitchFrame>& track, const speech::Word& word);

// A content word: one that realizes a lexicon concept (a noun, verb or adjective), not a
// pronoun or function word.
bool isContentWord(const speech::Word& word);

// A word for hand-built utterances.
language::Word makeWord(const std::string& text, const std::string& conceptName = "",
                        const std::string& accent = "");

}  // namespace animconv::test
