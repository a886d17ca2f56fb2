#include "behavior/score.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::behavior {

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
