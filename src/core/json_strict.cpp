#include "core/json_strict.h"

#include <algorithm>

namespace animconv {

void requireAgent(const JsonNode& node, const std::string& name, const std::vector<std::string>& agents) {
  if (std::find(agents.begin(), agents.end(), name) != agents.end()) return;
  std::string list;
  for (const auto& a : agents) list += (list.empty() ? "" : ", ") + a;
  node.fail("expected an agent of the scene (" + list + "), found '" + name + "'");
}

}  // namespace animconv
