#include "behavior/score.h"
#include "cli/stage_context.h"
#include "core/atomic_file.h"
#include "motion/animate.h"

namespace animconv::cli {

// Reads score.json, writes animation.glb (both figures, every frame; docs/motion.md).
void stageAnimate(const StageContext& ctx) {
  const behavior::Score score = behavior::readScore(ctx.outDir / "score.json");
  motion::AnimateOptions options;
  options.quiet = ctx.quiet;
  const motion::AnimateResult result = motion::animate(ctx.scene, score, options);
  writeFileAtomic(ctx.outDir / "animation.glb", result.glb);
}

}  // namespace animconv::cli
