#include "behavior/score.h"
#include "cli/stage_context.h"
#include "direction/direct.h"
#include "speech/timeline.h"

namespace animconv::cli {

// Reads speech.json, score.json and animation.glb, writes shots.json (docs/direction.md).
void stageDirect(const StageContext& ctx) {
  const speech::Timeline timeline = speech::readTimeline(ctx.outDir / "speech.json");
  const behavior::Score score = behavior::readScore(ctx.outDir / "score.json");
  const direction::FigureTrack track = direction::FigureTrack::load(ctx.outDir / "animation.glb");
  direction::writeShots(ctx.outDir / "shots.json", direction::direct(ctx.scene, timeline, score, track));
}

}  // namespace animconv::cli
