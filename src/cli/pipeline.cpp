#include "cli/stage_context.h"

#include <fmt/core.h>

#include "core/error.h"

namespace animconv::cli {

const std::vector<StageInfo>& pipelineStages() {
  static const std::vector<StageInfo> stages = {
      {"plan", "Plan the dialogue from the scene's world (§4.1)", "dialogue.json", stagePlan, 4},
      {"say", "Realize the dialogue as words with information structure and intonation (§4.1)",
       "utterances.json", stageSay, 4},
      {"speak", "Synthesize the speech with Festival and time every phoneme (§4.1)",
       "speech.wav, turn-NN.wav, speech.json", stageSpeak, 4},
      {"behave", "Generate gestures, facial actions, lip shapes, gaze and head moves (§4.2-4.10)",
       "score.json, bml/turn-NN.xml", stageBehave, 4},
      {"animate", "Turn the score into joint rotations and morph weights (§4.5, §4.10)",
       "animation.glb", stageAnimate, 2},
      {"direct", "Cut the conversation into shots and place a camera for each (He, Cohen, Salesin '96)",
       "shots.json", stageDirect, 2},
      {"render", "Ray trace every frame with Embree", "frames/NNNNN.png", stageRender, 2},
      {"mux", "Encode the frames and the speech into an MP4", "<scene>.mp4, <scene>.srt", stageMux, 2},
  };
  return stages;
}

void requireStageHandles(const StageInfo& stage, const scene::Scene& scene) {
  if (scene.agents.size() <= stage.maxAgents) return;
  const std::string message = fmt::format(
      "the {} stage handles at most {} agents so far; this scene has {}", stage.name, stage.maxAgents,
      scene.agents.size());
  if (scene.document) scene.document->root()["agents"].fail(message);
  throw InputError(scene.file.string() + ": agents: " + message);
}

}  // namespace animconv::cli
