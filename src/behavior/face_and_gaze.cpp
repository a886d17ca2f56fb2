#include "behavior/face_and_gaze.h"

#include "behavior/dyad.h"
#include "behavior/face_signals.h"
#include "behavior/gaze_net.h"
#include "behavior/lips.h"
#include "behavior/visemes.h"
#include "core/model_files.h"

namespace animconv::behavior {

namespace {

AgentScore& agentScore(Score& score, const std::string& name) {
  for (auto& a : score.agents)
    if (a.agent == name) return a;
  score.agents.push_back(AgentScore{});
  score.agents.back().agent = name;
  return score.agents.back();
}

}  // namespace

void generateFaceAndGaze(const scene::Scene& scene, const speech::Timeline& t, Score& score,
                         std::vector<patnet::Transition>* trace) {
  const VisemeTable visemes = VisemeTable::load(findModelFile(scene.file, "visemes.json"));
  const DyadModel dyad = DyadModel::load(scene, findModelFile(scene.file, "gaze-defaults.json"));
  GazeResult gaze = runGazeNets(scene, t, dyad);
  for (const auto& agent : scene.agents) {
    AgentScore& a = agentScore(score, agent.name);
    a.face = facialExpression(scene, t, agent);
    a.lips = lipShapes(t, agent.name, visemes, scene.render.fps);
    a.gaze = std::move(gaze.gaze[agent.name]);
    a.head = std::move(gaze.head[agent.name]);
  }
  if (trace) *trace = std::move(gaze.trace);
}

}  // namespace animconv::behavior
