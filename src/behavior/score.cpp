#include "behavior/score.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::behavior {

// The field list once for both directions; "concept" is the JSON key of conceptName.
template <typename J, typename G, typename F>
static void gestureFields(J& j, G& g, F&& field) {
  field(j, "id", g.id);
  field(j, "type", g.type);
  field(j, "concept", g.conceptName);
  field(j, "hands", g.hands);
  field(j, "words", g.words);
  field(j, "trajectory", g.trajectory);
  field(j, "phases", g.phases);
  field(j, "coarticulated", g.coarticulated);
  field(j, "foreshortened", g.foreshortened);
  field(j, "aborted", g.aborted);
  field(j, "reason", g.reason);
  field(j, "superimposedOn", g.superimposedOn);
}

void to_json(Json& j, const Gesture& g) {
  j = Json::object();
  gestureFields(j, g, [](Json& o, const char* key, const auto& v) { o[key] = v; });
}

void from_json(const Json& j, Gesture& g) {
  gestureFields(j, g, [](const Json& o, const char* key, auto& v) {
    if (o.contains(key)) o.at(key).get_to(v);
  });
}

const AgentScore& Score::agent(const std::string& name) const {
  for (const auto& a : agents)
    if (a.agent == name) return a;
  throw Error("score.json has no agent '" + name + "'");
}

void writeScore(const std::filesystem::path& path, const Score& s) { writeJsonAtomic(path, Json(s)); }

Score readScore(const std::filesystem::path& path) {
  return readContract<Score>(path, "behave", "score");
}

}  // namespace animconv::behavior
