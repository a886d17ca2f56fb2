#include "cli/stage_context.h"

namespace animconv::cli {

void stagePlan(const StageContext&) { throw StageNotBuilt("plan"); }

}  // namespace animconv::cli
