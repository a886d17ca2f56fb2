#pragma once
// The committed figure models (models/jack-tall.glb, models/jack-stout.glb) as motion sees them.
#include "figure/figure_model.h"
#include "motion/skeleton.h"

namespace animconv::motion::test {

const figure::FigureModel& figureModel(const std::string& name);  // loaded once
inline Skeleton figureSkeleton(const std::string& name) { return figureModel(name).skeleton(); }

}  // namespace animconv::motion::test
