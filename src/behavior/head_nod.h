#pragma once
// Head nods as neck joint motions (§4.10): "a sequence of joint motions for the neck,
// supplying both the angle and the angular velocity for each nod cycle". The same action
// serves different functions with different amplitude and number of cycles: the speaker's
// nod on an accent is larger than the listener's feedback nod.
#include <string>

#include "behavior/score.h"

namespace animconv::behavior {

enum class NodFunction { Accent, BackChannel };

// A nod starting at `start`; nodAmplitude is the agent's personality scale (1 = nominal).
HeadMove nod(NodFunction function, double start, double nodAmplitude);

}  // namespace animconv::behavior
