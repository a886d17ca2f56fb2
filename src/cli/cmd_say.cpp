#include <fmt/core.h>

#include "cli/stage_context.h"
#include "dialogue/dialogue.h"
#include "language/realize.h"

namespace animconv::cli {

void stageSay(const StageContext& ctx) {
  dialogue::Dialogue d = dialogue::readDialogue(ctx.outDir / "dialogue.json", &ctx.scene);
  language::Utterances u = language::realize(ctx.scene, d);
  language::writeUtterances(ctx.outDir / "utterances.json", u);
  if (!ctx.quiet) fmt::print("{}say: {} turns -> {}\n", language::transcript(u), u.turns.size(),
                             (ctx.outDir / "utterances.json").string());
}

}  // namespace animconv::cli
