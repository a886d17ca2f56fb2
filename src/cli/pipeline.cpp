#include "cli/stage_context.h"

namespace animconv::cli {

const std::vector<StageInfo>& pipelineStages() {
  static const std::vector<StageInfo> stages = {
      {"plan", "Plan the dialogue from the scene's world (§4.1)", "dialogue.json", stagePlan},
      {"say", "Realize the dialogue as words with information structure and intonation (§4.1)",
       "utterances.json", stageSay},
      {"speak", "Synthesize the speech with Festival and time every phoneme (§4.1)",
       "speech.wav, turn-NN.wav, speech.json", stageSpeak},
      {"behave", "Generate gestures, facial actions, lip shapes, gaze and head moves (§4.2-4.10)",
       "score.json, bml/turn-NN.xml", stageBehave},
      {"animate", "Turn the score into joint rotations and morph weights (§4.5, §4.10)",
       "animation.glb", stageAnimate},
      {"direct", "Cut the conversation into shots and place a camera for each (He, Cohen, Salesin '96)",
       "shots.json", stageDirect},
      {"render", "Ray trace every frame with Embree", "frames/NNNNN.png", stageRender},
      {"mux", "Encode the frames and the speech into an MP4", "<scene>.mp4, <scene>.srt", stageMux},
  };
  return stages;
}

}  // namespace animconv::cli
