#pragma once
// Beats as motion (§4.2, §4.4): a small down-and-up movement of the hand and wrist on the
// stressed syllable, superimposed on a running gesture or made from a beat position.
#include "behavior/score.h"

namespace animconv::motion {

// A beat: the hand dips and comes back up around `stroke` (§4.2: "a movement of the hand
// up and down").
struct BeatPulse {
  double start = 0, stroke = 0, end = 0;
  double amplitude = 1;           // 1 = the full beat of motion-limits
  double value(double t) const;   // 0..1, peaks at `stroke`
};

// A beat's pulse spans its stroke phase, or 0.12 s either side of the stroke when the beat
// has none (§4.4: a beat is one small baton-like movement on the stressed syllable).
BeatPulse beatPulse(const behavior::Gesture& g);

// A beat with no gesture under it raises the hand to a beat position first (§4.4: beats
// arise from the rhythm of speaking; the hand rises a little in front of the belly).
behavior::HandPose beatPose();

}  // namespace animconv::motion
