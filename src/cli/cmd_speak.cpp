#include "cli/stage_context.h"
#include "language/utterances.h"
#include "speech/synthesize.h"

namespace animconv::cli {

// utterances.json -> speech.wav, turn-NN.wav, speech.json (src/speech/, docs/speech.md).
void stageSpeak(const StageContext& ctx) {
  language::Utterances utterances = language::readUtterances(ctx.outDir / "utterances.json");
  speech::synthesize(ctx.scene, utterances, ctx.outDir);
}

}  // namespace animconv::cli
