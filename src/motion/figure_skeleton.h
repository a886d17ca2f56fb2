#pragma once
// The skeleton motion drives, read from a figure model (models/<model>.glb through
// figure::FigureModel): joints, rest transforms, ranges of motion and measures.
#include "figure/figure_model.h"
#include "motion/skeleton.h"

namespace animconv::motion {

Skeleton skeletonFromFigure(const figure::FigureModel& figure);

}  // namespace animconv::motion
