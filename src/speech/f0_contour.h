#pragma once
// ToBI labels -> F0 targets for one intonational phrase (§4.1: the accents and boundary tones
// chosen from the information structure are the ones spoken).
//
// The model is Pierrehumbert's (1980): the contour is a sequence of tonal targets (H, L) of
// the pitch accents, phrase accent and boundary tone, with straight-line interpolation between
// them, scaled inside a speaker's pitch range whose baseline and topline decline over the
// phrase. Where each target goes, and at which height, follows the ToBI-to-F0 rules of Jilka,
// Möhler and Dogil ("Rules for the generation of ToBI-based American English intonation",
// Speech Communication 28, 1999): a starred tone sits at a fixed percentage of the accented
// syllable's voiced part, a leading tone 0.2 s before it, and the phrase accent and boundary tone
// on the phrase's last syllable; heights are percentages of the range (0 = baseline, 100 = topline,
// beyond it for H-H%, below it for L-L%).
#include <optional>
#include <string>
#include <vector>

#include "speech/festival_engine.h"

namespace animconv::speech {

// The speaker's range at the start of a phrase, in Hz.
struct PitchRange {
  double baseline = 84;
  double topline = 140;
};

// A voice's range from its own F0 statistics, its excursions scaled by the personality's
// pitchRange (1 = the voice's own, 0.5 = half as wide), the whole range moved by its `pitch`
// (1 = the voice's own register, 1.3 = 30 % higher: baseline and topline multiplied, so the
// excursions keep their size in semitones).
PitchRange voicePitchRange(const VoiceInfo& voice, double pitchRange, double pitch = 1);

// The heights of the boundary tones, in percent of the range (see above). A voice's own in
// models/voices.json: where a voice's diphones stop voicing low in its range, its L-L% lands
// higher, so the fall is still heard.
struct BoundaryHeights {
  // H-H%: the H% after an H- phrase accent is upstepped above the topline (Pierrehumbert 1980);
  // JMD use 120, which a pitch tracker hears as a plateau after a high nucleus, not a question rise.
  double high = 140;
  double low = -20;           // L-L%
  double continuation = 40;   // the H% of L-H%
};

struct ContourSyllable {
  double start = 0, end = 0;
  double voicedStart = 0, voicedEnd = 0;   // first voiced segment's start .. last's end
  std::optional<std::string> accent;       // the pitch accent it bears, if any
};

struct ContourPhrase {
  std::vector<ContourSyllable> syllables;  // in time order
  std::string boundary = "L-L%";
  double start = 0, end = 0;               // of the utterance Festival made (pauses included)
};

struct Contour {
  std::vector<F0Target> targets;                     // in time order
  std::vector<std::optional<double>> starredTimes;   // per syllable: its starred tone's time
};

// Throws Error for a label that is not a ToBI pitch accent or boundary it knows; the caller
// adds which turn and word.
Contour tobiContour(const ContourPhrase& phrase, const PitchRange& range, const BoundaryHeights& heights = {});

// The known labels, for validating input.
bool isKnownAccent(const std::string& label);
bool isKnownBoundary(const std::string& label);

}  // namespace animconv::speech
