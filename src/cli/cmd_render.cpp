#include "cli/stage_context.h"

namespace animconv::cli {

void stageRender(const StageContext&) { throw StageNotBuilt("render"); }

}  // namespace animconv::cli
