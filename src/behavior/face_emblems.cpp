// Emblems (§4.6, §4.9): facial expressions "performed consciously" that "must be specified by
// the user". An agent's "emblems" list in the scene gives each one at a word or a time:
//   {"au": "AU12", "word": "fifty", "turn": 4, "amount": 0.6, "duration": 0.8, "meaning": "smile"}
//   {"au": "AU15", "at": 3.2, "duration": 1.0}
// "word" matches the agent's own words (case-insensitive), in every turn or in "turn" only;
// the emblem spans the word unless "duration" is given.
#include <algorithm>
#include <cctype>

#include "behavior/face_signals.h"
#include "core/json_document.h"

namespace animconv::behavior {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<JsonNode> agentNode(const scene::Scene& scene, const std::string& name) {
  if (!scene.document) return std::nullopt;
  JsonNode agents = scene.document->root()["agents"];
  for (const auto& a : agents.items())
    if (a["name"].asString() == name) return a;
  return std::nullopt;
}

FacialAction emblemSpan(const std::string& au, double start, double end, double amount, std::string reason) {
  FacialAction a;
  a.au = au;
  a.group = "emblem";
  a.start = start;
  a.end = std::max(end, start + 0.1);
  a.attackPeak = start + 0.25 * (a.end - start);
  a.relax = start + 0.75 * (a.end - start);
  a.amount = amount;
  a.reason = std::move(reason);
  return a;
}

}  // namespace

std::vector<FacialAction> emblems(const scene::Scene& scene, const speech::Timeline& t, const scene::Agent& agent) {
  std::vector<FacialAction> out;
  auto node = agentNode(scene, agent.name);
  if (!node) return out;
  auto list = node->find("emblems");
  if (!list) return out;
  for (const auto& e : list->items()) {
    e.allowOnly({"au", "word", "turn", "at", "duration", "amount", "meaning"});
    const std::string au = e["au"].asEnum(kActionUnits);
    const double amount = e.get("amount", 1.0, 0.0, 1.0);
    const std::string meaning = e.get("meaning", std::string("emblem"));
    std::optional<double> duration;
    if (auto d = e.find("duration")) duration = d->asNumber(0.05, 60);
    if (e.has("at") == e.has("word")) e.fail("expected exactly one of 'at' (seconds) or 'word'");
    if (auto at = e.find("at")) {
      const double start = at->asNumber(0, 1e5);
      out.push_back(emblemSpan(au, start, start + duration.value_or(1.0), amount, meaning + " at " + std::to_string(start) + " s"));
      continue;
    }
    const std::string word = lower(e["word"].asNonEmptyString());
    const int64_t turnOnly = e.getInt("turn", -1, -1, 100000);
    size_t found = 0;
    for (const auto& turn : t.turns) {
      if (turn.speaker != agent.name || (turnOnly >= 0 && turn.index != turnOnly)) continue;
      for (const auto& phrase : turn.phrases)
        for (const auto& w : phrase.words)
          if (lower(w.text) == word) {
            out.push_back(emblemSpan(au, w.start, duration ? w.start + *duration : w.end, amount,
                                     meaning + " on '" + w.text + "' (turn " + std::to_string(turn.index) + ")"));
            ++found;
          }
    }
    if (!found) e["word"].fail("no word '" + word + "' spoken by " + agent.name + (turnOnly >= 0 ? " in that turn" : ""));
  }
  return out;
}

}  // namespace animconv::behavior
