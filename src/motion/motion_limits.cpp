#include "motion/motion_limits.h"

#include "core/json_document.h"

namespace animconv::motion {

MotionLimits loadMotionLimits(const std::filesystem::path& path) {
  MotionLimits m;
  if (!std::filesystem::exists(path)) return m;
  auto doc = JsonDocument::parseFile(path);
  JsonNode r = doc->root();
  m.handSpeed = r.get("handSpeed", m.handSpeed, 0.05, 20.0);
  m.restSpeed = r.get("restSpeed", m.restSpeed, 0.05, 20.0);
  m.wristAngularSpeed = r.get("wristAngularSpeed", m.wristAngularSpeed, 1.0, 10000.0);
  m.handshapeAngularSpeed = r.get("handshapeAngularSpeed", m.handshapeAngularSpeed, 1.0, 10000.0);
  m.headAngularSpeed = r.get("headAngularSpeed", m.headAngularSpeed, 1.0, 10000.0);
  m.eyeAngularSpeed = r.get("eyeAngularSpeed", m.eyeAngularSpeed, 1.0, 10000.0);
  m.beatAmplitudeDegrees = r.get("beatAmplitudeDegrees", m.beatAmplitudeDegrees, 0.0, 45.0);
  return m;
}

}  // namespace animconv::motion
