#include "behavior/gesture_space.h"

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/json_document.h"

namespace animconv::behavior {

namespace {

double metresOf(const std::map<std::string, double>& table, const std::string& word, const char* what) {
  auto it = table.find(word);
  if (it == table.end()) throw Error(std::string("gesture space: unknown ") + what + " '" + word + "'");
  return it->second;
}

std::map<std::string, double> parseScale(const JsonNode& node, const std::vector<std::string>& words) {
  node.allowOnly(words);
  std::map<std::string, double> out;
  for (const auto& w : words) out[w] = node[w].asNumber(-3.0, 3.0);
  return out;
}

}  // namespace

glm::dvec3 GestureSpace::offset(const HandPose& pose, bool leftHand, double scale) const {
  const double side = leftHand ? 1.0 : -1.0;  // +x is the figure's left
  const glm::dvec3 p(-metresOf(laterals, pose.lateral, "lateral") + side * kHandOffset,
                     metresOf(heights, pose.height, "height"), metresOf(distances, pose.distance, "distance"));
  const glm::dvec3 centre(0.0, 0.0, metresOf(distances, "touching", "distance"));
  return centre + scale * (p - centre);
}

double GestureSpace::travel(const HandPose& from, const HandPose& to, bool leftHand, double scale) const {
  return glm::length(offset(to, leftHand, scale) - offset(from, leftHand, scale));
}

GestureSpace parseGestureSpace(const JsonNode& node) {
  node.allowOnly({"heights", "distances", "laterals"});
  GestureSpace s;
  s.heights = parseScale(node["heights"], kHeights);
  s.distances = parseScale(node["distances"], kDistances);
  s.laterals = parseScale(node["laterals"], kLaterals);
  return s;
}

GestureSpace loadGestureSpace(const std::filesystem::path& motionLimitsFile) {
  return parseGestureSpace(JsonDocument::parseFile(motionLimitsFile)->root()["gestureSpace"]);
}

}  // namespace animconv::behavior
