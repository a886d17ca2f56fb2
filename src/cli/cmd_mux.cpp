#include "cli/stage_context.h"

namespace animconv::cli {

void stageMux(const StageContext&) { throw StageNotBuilt("mux"); }

}  // namespace animconv::cli
