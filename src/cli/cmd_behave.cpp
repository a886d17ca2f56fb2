#include "cli/stage_context.h"

namespace animconv::cli {

void stageBehave(const StageContext&) { throw StageNotBuilt("behave"); }

}  // namespace animconv::cli
