#include "dialogue/dialogue.h"

#include "core/error.h"
#include "core/json_io.h"
#include "core/json_strict.h"

namespace animconv::dialogue {

namespace {

std::vector<std::string> agentNames(const scene::Scene* scene) {
  std::vector<std::string> names;
  if (scene)
    for (const auto& a : scene->agents) names.push_back(a.name);
  return names;
}

void checkContent(const JsonNode& node, const Content& c, const std::vector<std::string>& agents) {
  node["kind"].asEnum(kContentKinds);
  if (!c.agent.empty() && !agents.empty()) requireAgent(node["agent"], c.agent, agents);
  if (c.parts.empty()) return;
  const JsonNode parts = node["parts"];
  for (size_t i = 0; i < c.parts.size(); ++i) checkContent(parts.at(i), c.parts[i], agents);
}

}  // namespace

void writeDialogue(const std::filesystem::path& path, const Dialogue& d) { writeJsonAtomic(path, Json(d)); }

Dialogue parseDialogue(const JsonNode& root, const scene::Scene* scene) {
  const Dialogue d = readStrict<Dialogue>(root);
  const std::vector<std::string> agents = agentNames(scene);
  const JsonNode turns = root["turns"];
  for (size_t i = 0; i < d.turns.size(); ++i) {
    const Turn& t = d.turns[i];
    const JsonNode n = turns.at(i);
    if (t.index != static_cast<int>(i)) n["index"].fail("expected " + std::to_string(i) + ", the turn's place in the list");
    n["act"].asEnum(kDialogueActs);
    if (!agents.empty()) {
      requireAgent(n["speaker"], t.speaker, agents);
      requireAgent(n["addressee"], t.addressee, agents);
    }
    if (t.speaker == t.addressee) n["addressee"].fail("expected the other agent, not the speaker");
    checkContent(n["content"], t.content, agents);
  }
  const JsonNode events = root["events"];
  for (size_t i = 0; i < d.events.size(); ++i) {
    const Event& e = d.events[i];
    const JsonNode n = events.at(i);
    n["type"].asEnum(kEventTypes);
    if (e.afterTurn < -1 || e.afterTurn >= static_cast<int>(d.turns.size()))
      n["afterTurn"].fail("expected -1 (before the first turn) or a turn's index up to " +
                          std::to_string(static_cast<int>(d.turns.size()) - 1));
    if (!agents.empty()) requireAgent(n["agent"], e.agent, agents);
  }
  root["outcome"].asEnum(kOutcomes);
  return d;
}

Dialogue readDialogue(const std::filesystem::path& path, const scene::Scene* scene) {
  const auto doc = readJsonDocument(path, "plan");
  return parseDialogue(doc->root(), scene);
}

}  // namespace animconv::dialogue
