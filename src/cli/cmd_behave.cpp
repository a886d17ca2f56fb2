#include "behavior/behave.h"
#include "behavior/bml.h"
#include "cli/stage_context.h"
#include "motion/animate.h"
#include "speech/timeline.h"

namespace animconv::cli {

// Reads speech.json, writes score.json and bml/turn-NN.xml (and trace/ with --trace).
void stageBehave(const StageContext& ctx) {
  const speech::Timeline timeline = speech::readTimeline(ctx.outDir / "speech.json", &ctx.scene);
  behavior::BehaveOptions options;
  options.handshapes = motion::handshapeNames(ctx.scene);
  if (ctx.trace) options.traceDir = ctx.outDir / "trace";
  const behavior::Score score = behavior::behave(ctx.scene, timeline, options);
  behavior::writeBml(ctx.outDir / "bml", score, timeline);
  behavior::writeScore(ctx.outDir / "score.json", score);
}

}  // namespace animconv::cli
