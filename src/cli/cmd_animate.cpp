#include "cli/stage_context.h"

namespace animconv::cli {

void stageAnimate(const StageContext&) { throw StageNotBuilt("animate"); }

}  // namespace animconv::cli
