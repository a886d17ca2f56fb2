#pragma once
// The committed figure models (models/jack-tall.glb, models/jack-stout.glb) and gesture space
// (models/motion-limits.json) as motion sees them.
#include "figure/figure_model.h"
#include "motion/gesture_space.h"

namespace animconv::motion::test {

const figure::FigureModel& figureModel(const std::string& name);  // loaded once
inline Skeleton figureSkeleton(const std::string& name) { return figureModel(name).skeleton(); }

inline FigureGestureSpace figureSpace(const Skeleton& sk, double scale = 1.0) {
  return gestureSpaceFor(sk, behavior::loadGestureSpace("models/motion-limits.json"), scale);
}

}  // namespace animconv::motion::test
