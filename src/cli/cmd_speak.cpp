#include "cli/stage_context.h"
#include "core/json_io.h"
#include "language/utterances.h"
#include "speech/sayable.h"
#include "speech/synthesize.h"

namespace animconv::cli {

// utterances.json -> speech.wav, turn-NN.wav, speech.json (src/speech/, docs/speech.md).
void stageSpeak(const StageContext& ctx) {
  const auto document = readJsonDocument(ctx.outDir / "utterances.json", "say");
  const language::Utterances utterances = language::parseUtterances(document->root(), &ctx.scene);
  speech::checkSayable(utterances, document.get());  // located at the word Festival cannot say
  speech::synthesize(ctx.scene, utterances, ctx.outDir);
}

}  // namespace animconv::cli
