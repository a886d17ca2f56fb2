#include "behavior/gesture_limits.h"

#include "behavior/gesture_dictionary.h"
#include "core/json_document.h"

namespace animconv::behavior {

static std::map<std::string, double> parseScale(const JsonNode& node, const std::vector<std::string>& words) {
  node.allowOnly(words);
  std::map<std::string, double> out;
  for (const auto& w : words) out[w] = node[w].asNumber(-3.0, 3.0);
  return out;
}

GestureLimits parseGestureLimits(const JsonNode& root) {
  GestureLimits l;
  static_cast<scene::MotionLimits&>(l) = scene::parseMotionLimits(root);
  const JsonNode space = root["gestureSpace"];
  space.allowOnly({"heights", "distances", "laterals"});
  l.heights = parseScale(space["heights"], kHeights);
  l.distances = parseScale(space["distances"], kDistances);
  l.laterals = parseScale(space["laterals"], kLaterals);
  const JsonNode rest = root["rest"];
  rest.allowOnly({"left", "right"});
  l.restLeft = parseHandPose(rest["left"]);
  l.restRight = parseHandPose(rest["right"]);
  return l;
}

GestureLimits loadGestureLimits(const std::filesystem::path& path) {
  auto doc = JsonDocument::parseFile(path);
  return parseGestureLimits(doc->root());
}

}  // namespace animconv::behavior
