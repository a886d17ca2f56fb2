#include "cli/stage_context.h"

namespace animconv::cli {

void stageSpeak(const StageContext&) { throw StageNotBuilt("speak"); }

}  // namespace animconv::cli
