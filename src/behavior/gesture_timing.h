#pragma once
// Timing of the symbolic gestures (§4.2), per intonational phrase: a representational
// gesture's preparation begins at or before the start of the phrase and ends at or before
// the nuclear stress; its stroke coincides with (or falls just before) the nuclear stress;
// its relaxation begins no sooner than the end of the stroke or of the last beat in the
// phrase and ends around the end of the phrase. Beats coincide with the stressed syllable
// of their word. Every gesture stays inside the speaker's window: from the start of the
// turn (a listener does not gesture) to the start of the next one (the hands are at rest
// before the next speaker begins).
#include <string>
#include <vector>

#include "behavior/gesture_limits.h"
#include "behavior/gesture_spec.h"
#include "behavior/score.h"

namespace animconv::behavior {

struct SpeakingWindow {
  double earliest = 0;                   // the turn's start
  double latest = 0;                     // the next turn's start (or the end of the speech)
};

// A call timed: its performance (phases as §4.2 sets them; the nets may change them) with
// what the nets need to shorten it.
struct PlannedGesture : GesturePerformance {
  GestureCall call;
  double preparationFull = 0;            // seconds of a full preparation and relaxation
  double relaxationFull = 0;
};

SpeakingWindow speakingWindow(const speech::Timeline& t, size_t turn);

// The stroke on the accented vowel: the peak `strokeAnticipation` before it.
void timeStroke(PlannedGesture& g, double vowel, double anticipation);
void timePreparation(PlannedGesture& g, const speech::Phrase& phrase, const SpeakingWindow& w);
void timeRelaxation(PlannedGesture& g, const speech::Phrase& phrase, double lastBeatEnd, const SpeakingWindow& w,
                    const GestureLimits& limits);
void timeBeat(PlannedGesture& g, double stressedVowel, const SpeakingWindow& w, const GestureLimits& limits);
// A beat that would still be returning when the next begins goes straight into it.
void chainBeats(std::vector<PlannedGesture*>& beats);

// Every call of the turn, timed; ordered by start.
std::vector<PlannedGesture> planGestures(const speech::Turn& turn, const std::vector<GestureCall>& calls,
                                         const GestureDictionary& dictionary, const GestureLimits& limits,
                                         const SpeakingWindow& window);

void addReason(PlannedGesture& g, const std::string& why);

}  // namespace animconv::behavior
