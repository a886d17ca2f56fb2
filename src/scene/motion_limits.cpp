#include "scene/motion_limits.h"

#include <vector>

#include "core/json_document.h"

namespace animconv::scene {

namespace {

struct Field {
  const char* name;
  double MotionLimits::*value;
  double lo, hi;
};

// Every number of the file with its accepted range.
const Field kFields[] = {
    {"handSpeed", &MotionLimits::handSpeed, 0.05, 20.0},
    {"restSpeed", &MotionLimits::restSpeed, 0.05, 20.0},
    {"wristAngularSpeed", &MotionLimits::wristAngularSpeed, 1.0, 10000.0},
    {"handshapeAngularSpeed", &MotionLimits::handshapeAngularSpeed, 1.0, 10000.0},
    {"headAngularSpeed", &MotionLimits::headAngularSpeed, 1.0, 10000.0},
    {"eyeAngularSpeed", &MotionLimits::eyeAngularSpeed, 1.0, 10000.0},
    {"beatAmplitudeDegrees", &MotionLimits::beatAmplitudeDegrees, 0.0, 45.0},
    {"preparation", &MotionLimits::preparation, 0.02, 5.0},
    {"relaxation", &MotionLimits::relaxation, 0.02, 5.0},
    {"minPreparation", &MotionLimits::minPreparation, 0.0, 5.0},
    {"minStroke", &MotionLimits::minStroke, 0.0, 5.0},
    {"minRelaxation", &MotionLimits::minRelaxation, 0.0, 5.0},
    {"restDwell", &MotionLimits::restDwell, 0.0, 5.0},
};

}  // namespace

MotionLimits parseMotionLimits(const JsonNode& root) {
  std::vector<std::string> allowed = {"description", "gestureSpace", "rest"};  // the last two: behave's
  for (const Field& f : kFields) allowed.emplace_back(f.name);
  root.allowOnly(allowed);
  MotionLimits m;
  for (const Field& f : kFields) m.*f.value = root.get(f.name, m.*f.value, f.lo, f.hi);
  if (m.minPreparation > m.preparation) root["minPreparation"].fail("expected at most 'preparation'");
  if (m.minRelaxation > m.relaxation) root["minRelaxation"].fail("expected at most 'relaxation'");
  return m;
}

MotionLimits loadMotionLimits(const std::filesystem::path& path) {
  auto doc = JsonDocument::parseFile(path);
  return parseMotionLimits(doc->root());
}

}  // namespace animconv::scene
