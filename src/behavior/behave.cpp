#include "behavior/behave.h"

#include "behavior/dyad.h"
#include "behavior/face_and_gaze.h"
#include "behavior/face_signals.h"
#include "behavior/visemes.h"
#include "behavior/gesture_generator.h"
#include "core/model_files.h"
#include "patnet/trace.h"

namespace animconv::behavior {

static AgentScore& agentScore(Score& score, const std::string& name) {
  for (auto& a : score.agents)
    if (a.agent == name) return a;
  return score.agents.emplace_back(AgentScore{name, {}, {}, {}, {}, {}});
}

// Gestures (§4.2-4.4): parse-net, gest-nets and beat-nets.
static void addGestures(Score& score, const scene::Scene& scene, const speech::Timeline& timeline,
                        const BehaveOptions& options) {
  const GestureDictionary dictionary = withSceneGestures(
      loadGestureDictionary(options.gestureDictionary.value_or(findModelFile(scene.file, "gestures.json")), options.handshapes),
      scene, options.handshapes);
  const GestureLimits limits =
      loadGestureLimits(options.motionLimits.value_or(findModelFile(scene.file, "motion-limits.json")), options.handshapes);
  GestureResult result = generateGestures(scene, timeline, dictionary, limits);
  for (auto& [agent, gestures] : result.gestures) agentScore(score, agent).gestures = std::move(gestures);
  if (options.traceDir) patnet::writeTrace(*options.traceDir / "gestures.tsv", result.trace);
}

Score behave(const scene::Scene& scene, const speech::Timeline& timeline, const BehaveOptions& options) {
  Score score;
  score.scene = timeline.scene.empty() ? scene.name : timeline.scene;
  score.fps = scene.render.fps;
  score.duration = timeline.duration;
  for (const auto& agent : scene.agents) agentScore(score, agent.name);
  addGestures(score, scene, timeline, options);
  std::vector<patnet::Transition> gazeTrace;  // face, lips, gaze and head (§4.6-4.10)
  generateFaceAndGaze(scene, timeline, score, options.traceDir ? &gazeTrace : nullptr);
  if (options.traceDir) patnet::writeTrace(*options.traceDir / "gaze.tsv", gazeTrace);
  return score;
}

void checkInputs(const scene::Scene& scene, const std::map<std::string, std::vector<std::string>>& phoneSets,
                 const HandshapeNames& handshapes) {
  withSceneGestures(loadGestureDictionary(findModelFile(scene.file, "gestures.json"), handshapes), scene, handshapes);
  loadGestureLimits(findModelFile(scene.file, "motion-limits.json"), handshapes);
  const VisemeTable visemes = VisemeTable::load(findModelFile(scene.file, "visemes.json"));
  for (const auto& [set, phones] : phoneSets) visemes.checkCovers(set, phones);
  DyadModel::load(scene, findModelFile(scene.file, "gaze-defaults.json"));
  for (const auto& agent : scene.agents) checkEmblems(agent);
}

}  // namespace animconv::behavior
