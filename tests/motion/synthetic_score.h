#pragma once
// A short score built by hand for the bank scene's two agents: a two-handed iconic stroke, a
// brow raise, lip keys and a gaze shift for Gilbert, a nod and a blink for George.
#include "behavior/score.h"

namespace animconv::motion::test {

behavior::Score bankScore(double duration);

}  // namespace animconv::motion::test
