#include "behavior/score.h"

#include <algorithm>
#include <set>

#include "behavior/face_signals.h"
#include "behavior/gaze_targets.h"
#include "behavior/visemes.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/json_strict.h"

namespace animconv::behavior {

namespace {

constexpr double kSlack = 1e-6;  // seconds

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// One or two of kDirections joined by '-'.
void checkDirection(const JsonNode& n) {
  const std::string d = n.asString();
  const size_t dash = d.find('-');
  const bool ok = dash == std::string::npos ? contains(kDirections, d)
                                            : contains(kDirections, d.substr(0, dash)) &&
                                                  contains(kDirections, d.substr(dash + 1));
  if (!ok) n.fail("expected a direction: one or two of forward, back, up, down, left, right, in, out joined by '-', found '" + d + "'");
}

void checkHandPose(const JsonNode& n, const HandPose& pose, const std::vector<std::string>* handshapes) {
  n["height"].asEnum(kHeights);
  n["distance"].asEnum(kDistances);
  n["lateral"].asEnum(kLaterals);
  checkDirection(n["fingers"]);
  checkDirection(n["palm"]);
  if (handshapes) n["handshape"].asEnum(*handshapes);
  else if (pose.handshape.empty()) n["handshape"].fail("expected the name of a handshape");
}

void checkGesture(const JsonNode& n, const Gesture& g, const std::set<std::string>& ids,
                  const std::vector<std::string>* handshapes) {
  n["type"].asEnum(kGestureTypes);
  n["hands"].asEnum(kHands);
  const JsonNode words = n["words"];
  for (size_t w = 0; w < g.words.size(); ++w) {
    const JsonNode wn = words.at(w);
    for (const char* k : {"turn", "phrase", "word"}) wn[k].asInt(0, 1000000);
  }
  const JsonNode trajectory = n["trajectory"];
  for (size_t k = 0; k < g.trajectory.size(); ++k) {
    const JsonNode kn = trajectory.at(k);
    kn["at"].asNumber(0, 1);
    if (g.trajectory[k].left) checkHandPose(kn["left"], *g.trajectory[k].left, handshapes);
    if (g.trajectory[k].right) checkHandPose(kn["right"], *g.trajectory[k].right, handshapes);
  }
  const GesturePhases& p = g.phases;
  const double times[] = {p.start, p.ready, p.strokeStart, p.stroke, p.strokeEnd, p.relax, p.end};
  const char* names[] = {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"};
  if (p.start < -kSlack) n["phases"]["start"].fail("expected a time from 0 s on");
  for (int i = 1; i < 7; ++i)
    if (times[i] < times[i - 1] - kSlack)
      n["phases"][names[i]].fail(std::string("expected a time at or after ") + names[i - 1]);
  if (g.superimposedOn && !ids.count(*g.superimposedOn))
    n["superimposedOn"].fail("expected the id of another gesture of this agent, found '" + *g.superimposedOn + "'");
}

// "other" and "up" name the agent looked at in a group; "at" is one of the scene's other agents.
void checkGazeAt(const JsonNode& gn, const GazeShift& g, const std::string& agent, const scene::Scene* scene) {
  const bool atAgent = g.target == "other" || g.target == "up";
  if (!g.at.empty() && !atAgent) gn["at"].fail("expected no \"at\" for the target '" + g.target + "'");
  if (!scene) return;
  if (atAgent && g.at.empty() && scene->agents.size() > 2)
    gn.fail("expected \"at\": the agent looked at, in a scene of " + std::to_string(scene->agents.size()) + " agents");
  if (!g.at.empty() && (g.at == agent || !scene->findAgent(g.at)))
    gn["at"].fail("expected the name of another agent in the scene, found '" + g.at + "'");
}

void checkAgent(const JsonNode& n, const AgentScore& a, const std::vector<std::string>* handshapes,
                const scene::Scene* scene) {
  std::set<std::string> ids;
  const JsonNode gestures = n["gestures"];
  for (size_t i = 0; i < a.gestures.size(); ++i)
    if (!ids.insert(a.gestures[i].id).second || a.gestures[i].id.empty())
      gestures.at(i)["id"].fail("expected an id no other gesture of this agent has");
  for (size_t i = 0; i < a.gestures.size(); ++i) checkGesture(gestures.at(i), a.gestures[i], ids, handshapes);

  const JsonNode face = n["face"];
  for (size_t i = 0; i < a.face.size(); ++i) {
    const FacialAction& f = a.face[i];
    const JsonNode fn = face.at(i);
    fn["au"].asEnum(kActionUnits);
    fn["group"].asEnum(kFaceGroups);
    fn["amount"].asNumber(0, 1);
    if (f.start < -kSlack) fn["start"].fail("expected a time from 0 s on");
    if (f.attackPeak < f.start - kSlack) fn["attackPeak"].fail("expected a time at or after start");
    if (f.relax < f.attackPeak - kSlack) fn["relax"].fail("expected a time at or after attackPeak");
    if (f.end < f.relax - kSlack) fn["end"].fail("expected a time at or after relax");
  }
  const JsonNode lips = n["lips"];
  for (size_t i = 0; i < a.lips.size(); ++i) {
    const JsonNode ln = lips.at(i);
    if (a.lips[i].time < -kSlack || (i > 0 && a.lips[i].time < a.lips[i - 1].time))
      ln["time"].fail("expected a time from 0 s on, at or after the key before");
    ln["viseme"].asEnum(kVisemes);
    const JsonNode weights = ln["weights"];
    for (size_t k = 0; k < a.lips[i].weights.size(); ++k) {
      weights.at(k).at(0).asEnum(kVisemes);
      weights.at(k).at(1).asNumber(0, 1);
    }
  }
  const JsonNode gaze = n["gaze"];
  for (size_t i = 0; i < a.gaze.size(); ++i) {
    const JsonNode gn = gaze.at(i);
    gn["start"].asNumber(0, 1e5);
    gn["duration"].asNumber(0, 60);
    gn["target"].asEnum(kGazeTargets);
    checkGazeAt(gn, a.gaze[i], a.agent, scene);
    for (size_t k = 0; k < 3; ++k) gn["point"].at(k).asNumber(-1e3, 1e3);
  }
  const JsonNode head = n["head"];
  for (size_t i = 0; i < a.head.size(); ++i) {
    const JsonNode hn = head.at(i);
    hn["lexeme"].asEnum(kHeadLexemes);
    hn["start"].asNumber(0, 1e5);
    if (a.head[i].end < a.head[i].start - kSlack) hn["end"].fail("expected a time at or after start");
    hn["cycles"].asInt(1, 100);
    hn["angleDegrees"].asNumber(-90, 90);
    hn["angularVelocity"].asNumber(0.001, 10000);
  }
}

}  // namespace

const AgentScore& Score::agent(const std::string& name) const {
  for (const auto& a : agents)
    if (a.agent == name) return a;
  throw InputError("score.json has no agent '" + name + "'");
}

void writeScore(const std::filesystem::path& path, const Score& s) { writeJsonAtomic(path, Json(s)); }

Score parseScore(const JsonNode& root, const scene::Scene* scene, const std::vector<std::string>* handshapes) {
  const Score s = readStrict<Score>(root);
  root["fps"].asNumber(1, 120);
  root["duration"].asNumber(0, 1e5);
  const JsonNode agents = root["agents"];
  std::set<std::string> names;
  for (size_t i = 0; i < s.agents.size(); ++i) {
    const JsonNode an = agents.at(i);
    if (!names.insert(s.agents[i].agent).second) an["agent"].fail("expected one score per agent; '" + s.agents[i].agent + "' has two");
    if (scene && !scene->findAgent(s.agents[i].agent)) {
      std::vector<std::string> list;
      for (const auto& a : scene->agents) list.push_back(a.name);
      requireAgent(an["agent"], s.agents[i].agent, list);
    }
    checkAgent(an, s.agents[i], handshapes, scene);
  }
  if (scene)
    for (const auto& a : scene->agents)
      if (!names.count(a.name)) agents.fail("expected a score for every agent of the scene; " + a.name + " has none");
  return s;
}

Score readScore(const std::filesystem::path& path, const scene::Scene* scene, const std::vector<std::string>* handshapes) {
  const auto doc = readJsonDocument(path, "behave");
  return parseScore(doc->root(), scene, handshapes);
}

}  // namespace animconv::behavior
