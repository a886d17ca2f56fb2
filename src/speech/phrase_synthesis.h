#pragma once
// One intonational phrase spoken by Festival with the contour of its ToBI labels
// (f0_contour.h), trimmed to its speech: Festival's leading and trailing pauses are cut, so
// the silence between phrases and turns is exactly the one the timeline says.
#include <cstdint>
#include <string>
#include <vector>

#include "language/utterances.h"
#include "speech/f0_contour.h"
#include "speech/festival_engine.h"
#include "speech/timeline.h"

namespace animconv::speech {

struct SpokenPhrase {
  Phrase phrase;                  // times in seconds from the start of `samples`
  std::vector<Phoneme> phonemes;  // every segment in order, "pau" for Festival's inner pauses
  std::vector<Pause> pauses;      // Festival's inner pauses (between words of the phrase)
  std::vector<int16_t> samples;   // at the timeline's sample rate
};

// `turn` names the turn in errors. The engine's lock must be held and the voice selected.
SpokenPhrase speakPhrase(FestivalEngine& festival, const language::IntonationalPhrase& ip,
                         const PitchRange& range, const BoundaryHeights& heights, double durationStretch,
                         int sampleRate, const std::string& turn);

// Moves every time of a phrase by `dt` seconds.
void shiftPhrase(Phrase& phrase, double dt);

}  // namespace animconv::speech
