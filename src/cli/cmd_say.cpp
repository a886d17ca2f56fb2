#include "cli/stage_context.h"

namespace animconv::cli {

void stageSay(const StageContext&) { throw StageNotBuilt("say"); }

}  // namespace animconv::cli
