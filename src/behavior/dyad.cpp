#include "behavior/dyad.h"

#include "core/json_document.h"

namespace animconv::behavior {

namespace {

const char* kActivities[] = {"talking", "bothTalking", "pausing"};
const char* kGazes[] = {"mutual", "holderOnly", "otherOnly", "neither"};

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

std::optional<JsonNode> agentNode(const scene::Scene& scene, const std::string& name) {
  if (!scene.document) return std::nullopt;
  for (const auto& a : scene.document->root()["agents"].items())
    if (a["name"].asString() == name) return a;
  return std::nullopt;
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

FloorTable parseFloorTable(const JsonNode& node, const FloorTable* base) {
  node.allowOnly({"description", "floorShare", "backChannelNod", "states"});
  FloorTable t = base ? *base : FloorTable{};
  t.floorShare = node.get("floorShare", t.floorShare, 0.0, 1.0);
  t.backChannelNod = node.get("backChannelNod", t.backChannelNod, 0.0, 1.0);
  if (auto states = node.find("states")) {
    states->allowOnly({kActivities[0], kActivities[1], kActivities[2]});
    for (int a = 0; a < 3; ++a) {
      auto row = states->find(kActivities[a]);
      if (!row) {
        if (!base) states->fail(std::string("missing activity '") + kActivities[a] + "'");
        continue;
      }
      row->allowOnly({kGazes[0], kGazes[1], kGazes[2], kGazes[3]});
      double sum = 0;
      for (int g = 0; g < 4; ++g) sum += t.weights[a][g] = (*row)[kGazes[g]].asNumber(0, 1e6);
      if (sum <= 0) row->fail("expected at least one state with a positive probability");
    }
  }
  return t;
}

DyadModel DyadModel::load(const scene::Scene& scene, const std::filesystem::path& defaults) {
  auto doc = JsonDocument::parseFile(defaults);
  JsonNode root = doc->root();
  root.allowOnly({"description", "roles"});
  std::map<std::string, FloorTable> roles;
  for (const auto& [role, table] : root["roles"].members()) roles[role] = parseFloorTable(table, nullptr);
  DyadModel m;
  for (const auto& agent : scene.agents) {
    auto it = roles.find(agent.role);
    const FloorTable* base = it == roles.end() ? nullptr : &it->second;
    auto node = agentNode(scene, agent.name);
    auto own = node ? node->find("gaze") : std::nullopt;
    if (own) {
      m.agents_[agent.name] = parseFloorTable(*own, base);
    } else if (base) {
      m.agents_[agent.name] = *base;
    } else {
      std::string list;
      for (const auto& [r, t] : roles) list += (list.empty() ? "" : ", ") + r;
      if (node) (*node)["role"].fail("no gaze table for the role '" + agent.role + "' in " + defaults.string() +
                                     " (roles: " + list + "); give the agent a \"gaze\" table");
      throw Error(defaults.string() + ": no gaze table for the role '" + agent.role + "'");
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
NodeProbabilities DyadModel::nodeProbabilities(const std::string& holder) const {
  const FloorTable& t = tableOf(holder);
  std::string other;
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
