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
  // Fields of other stages (head and eye speeds, ...) are allowed and ignored here.
  GestureLimits l;
  l.handSpeed = root.get("handSpeed", l.handSpeed, 0.05, 20.0);
  l.preparation = root.get("preparation", l.preparation, 0.02, 5.0);
  l.relaxation = root.get("relaxation", l.relaxation, 0.02, 5.0);
  l.minPreparation = root.get("minPreparation", l.minPreparation, 0.0, 5.0);
  l.minStroke = root.get("minStroke", l.minStroke, 0.0, 5.0);
  l.minRelaxation = root.get("minRelaxation", l.minRelaxation, 0.0, 5.0);
  l.restDwell = root.get("restDwell", l.restDwell, 0.0, 5.0);
  if (l.minPreparation > l.preparation) root["minPreparation"].fail("expected at most 'preparation'");
  if (l.minRelaxation > l.relaxation) root["minRelaxation"].fail("expected at most 'relaxation'");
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
