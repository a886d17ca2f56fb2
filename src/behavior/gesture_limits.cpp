#include "behavior/gesture_limits.h"

#include "behavior/gesture_dictionary.h"
#include "core/json_document.h"

namespace animconv::behavior {

GestureLimits parseGestureLimits(const JsonNode& root, const HandshapeNames& handshapes) {
  GestureLimits l;
  static_cast<scene::MotionLimits&>(l) = scene::parseMotionLimits(root);
  l.space = parseGestureSpace(root["gestureSpace"]);
  const JsonNode rest = root["rest"];
  rest.allowOnly({"left", "right"});
  l.restLeft = parseHandPose(rest["left"], handshapes);
  l.restRight = parseHandPose(rest["right"], handshapes);
  return l;
}

GestureLimits loadGestureLimits(const std::filesystem::path& path, const HandshapeNames& handshapes) {
  auto doc = JsonDocument::parseFile(path);
  return parseGestureLimits(doc->root(), handshapes);
}

}  // namespace animconv::behavior
