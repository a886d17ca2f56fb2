#include <fmt/core.h>

#include "cli/stage_context.h"
#include "dialogue/plan_dialogue.h"

namespace animconv::cli {

void stagePlan(const StageContext& ctx) {
  dialogue::Dialogue d = dialogue::planDialogue(ctx.scene);
  std::filesystem::create_directories(ctx.outDir);
  dialogue::writeDialogue(ctx.outDir / "dialogue.json", d);
  if (!ctx.quiet)
    fmt::print("plan: {} turns, {} -> {}\n", d.turns.size(), d.outcome, (ctx.outDir / "dialogue.json").string());
}

}  // namespace animconv::cli
