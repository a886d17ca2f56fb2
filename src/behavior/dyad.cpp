#include "behavior/dyad.h"

#include "core/json_document.h"
#include "scene/gaze_table.h"

namespace animconv::behavior {

namespace {

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

// `own` over `base`: what the table gives replaces the base's.
FloorTable merged(const scene::GazeTable& own, const FloorTable& base) {
  FloorTable t = base;
  if (own.floorShare) t.floorShare = *own.floorShare;
  if (own.backChannelNod) t.backChannelNod = *own.backChannelNod;
  for (size_t a = 0; a < own.states.size(); ++a)
    if (own.states[a]) t.weights[a] = *own.states[a];
  return t;
}

}  // namespace

double FloorTable::holderGazes(Activity a) const {
  const double m = weight(a, DyadGaze::Mutual), h = weight(a, DyadGaze::HolderOnly);
  const double o = weight(a, DyadGaze::OtherOnly), n = weight(a, DyadGaze::Neither);
  return ratio(m + h, m + h + o + n);
}

double FloorTable::otherGazes(Activity a, bool holder) const {
  if (holder) return ratio(weight(a, DyadGaze::Mutual), weight(a, DyadGaze::Mutual) + weight(a, DyadGaze::HolderOnly));
  return ratio(weight(a, DyadGaze::OtherOnly), weight(a, DyadGaze::OtherOnly) + weight(a, DyadGaze::Neither));
}

double FloorTable::holderGazesGiven(Activity a, bool other) const {
  if (other) return ratio(weight(a, DyadGaze::Mutual), weight(a, DyadGaze::Mutual) + weight(a, DyadGaze::OtherOnly));
  return ratio(weight(a, DyadGaze::HolderOnly), weight(a, DyadGaze::HolderOnly) + weight(a, DyadGaze::Neither));
}

BystanderTable parseBystanderTable(const JsonNode& node) {
  node.allowOnly({"looksAtSpeaker", "backChannel", "backChannelNod", "speakerGlances"});
  BystanderTable t;
  t.looksAtSpeaker = node["looksAtSpeaker"].asNumber(0, 1);
  t.backChannel = node["backChannel"].asNumber(0, 1);
  t.backChannelNod = node["backChannelNod"].asNumber(0, 1);
  t.speakerGlances = node["speakerGlances"].asNumber(0, 1);
  return t;
}

std::map<std::string, FloorTable> parseGazeDefaults(const JsonNode& root) {
  root.allowOnly({"description", "roles", "bystanders"});
  std::map<std::string, FloorTable> roles;
  for (const auto& [role, node] : root["roles"].members()) {
    const scene::GazeTable table = scene::parseGazeTable(node);
    for (size_t a = 0; a < table.states.size(); ++a)
      if (!table.states[a]) table.place.fail("missing the states of activity '" + scene::kGazeActivities[a] + "'");
    roles[role] = merged(table, FloorTable{});
  }
  return roles;
}

DyadModel DyadModel::load(const scene::Scene& scene, const std::filesystem::path& defaults) {
  auto doc = JsonDocument::parseFile(defaults);
  const std::map<std::string, FloorTable> roles = parseGazeDefaults(doc->root());
  DyadModel m;
  m.bystanders_ = parseBystanderTable(doc->root()["bystanders"]);
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const scene::Agent& agent = scene.agents[i];
    auto it = roles.find(agent.role);
    if (it != roles.end()) {
      m.agents_[agent.name] = agent.gaze ? merged(*agent.gaze, it->second) : it->second;
    } else if (agent.gaze && agent.gaze->complete()) {
      m.agents_[agent.name] = merged(*agent.gaze, FloorTable{});
    } else {
      std::string list;
      for (const auto& [r, t] : roles) list += (list.empty() ? "" : ", ") + r;
      scene.fail("/agents/" + std::to_string(i) + "/role",
                 "no gaze table for the role '" + agent.role + "' in " + defaults.string() + " (roles: " + list +
                     "); give the agent a \"gaze\" table with the states of every activity");
    }
  }
  return m;
}

const FloorTable& DyadModel::tableOf(const std::string& agent) const { return agents_.at(agent); }

double DyadModel::stateProbability(const std::string& holder, Activity a, DyadGaze g) const {
  double shares = 0;
  for (const auto& [name, t] : agents_) shares += t.floorShare;
  const FloorTable& t = tableOf(holder);
  double sum = 0;
  for (const auto& row : t.weights)
    for (double w : row) sum += w;
  return ratio(t.floorShare, shares) * ratio(t.weight(a, g), sum);
}

// Each node's state set, relative to the state it is entered in (§4.8).
NodeProbabilities DyadModel::nodeProbabilities(const std::string& holder, const std::string& addressee) const {
  const FloorTable& t = tableOf(holder);
  std::string other = addressee;
  if (other.empty())
    for (const auto& [name, table] : agents_)
      if (name != holder) other = name;
  const FloorTable& listener = other.empty() ? t : tableOf(other);
  NodeProbabilities p;
  // Talking, seeking the other's eyes: mutual gaze.
  p.shortTurnSpeaker = t.holderGazesGiven(Activity::Talking, true);
  p.shortTurnListener = t.otherGazes(Activity::Talking, true);
  p.beginningOfTurn = 1 - t.holderGazes(Activity::Talking);
  p.accent = t.holderGazes(Activity::Talking);
  p.question = t.holderGazesGiven(Activity::Talking, true);
  p.questionListener = t.otherGazes(Activity::Talking, true);
  p.answer = 1 - t.holderGazesGiven(Activity::Talking, true);
  // Pausing: the floor is about to pass, or is held through a grammatical pause.
  p.endOfTurn = t.holderGazes(Activity::Pausing);
  p.turnRequest = t.otherGazes(Activity::Pausing, true);
  p.withinTurn = t.holderGazes(Activity::Pausing);
  p.backChannel = t.otherGazes(Activity::Pausing, true);
  p.backChannelUnsignalled = t.otherGazes(Activity::Pausing, false);
  p.backChannelNod = listener.backChannelNod;
  p.backChannelNodUnsignalled = listener.backChannelNod * ratio(p.backChannelUnsignalled, p.backChannel);
  // Both talking (the listener's "mhm" over the resumed speech): the speaker looks away.
  p.continuation = 1 - t.holderGazes(Activity::BothTalking);
  return p;
}

}  // namespace animconv::behavior
