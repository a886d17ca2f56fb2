#pragma once
// A slight breathing idle so that a still figure lives: the chest rises and the shoulders
// lift a little, about fifteen breaths a minute, each agent on its own seeded phase.
#include "motion/skeleton.h"

namespace animconv::motion {

struct Breathing {
  double period = 4.0;        // seconds per breath
  double phase = 0;           // 0..1, from the agent's seeded stream
  double chestDegrees = 0.8;  // spine extension at full inhalation
  double shoulderDegrees = 1.0;

  double inhalation(double t) const;  // 0..1
  void apply(const Skeleton& skeleton, double t, Pose& pose) const;
};

}  // namespace animconv::motion
