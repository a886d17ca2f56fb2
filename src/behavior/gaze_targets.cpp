#include "behavior/gaze_targets.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace animconv::behavior {

std::array<double, 3> gazePoint(const scene::Scene& scene, const std::string& agent, const std::string& target,
                                const std::string& at) {
  const scene::Agent& me = scene.agent(agent);
  const std::array<double, 3> eye{me.position[0], me.position[1] + kEyeHeight, me.position[2]};
  if (target == "other" || target == "up") {
    const scene::Agent& other = at.empty() ? scene.other(agent) : scene.agent(at);
    const std::array<double, 3> otherEye{other.position[0], other.position[1] + kEyeHeight, other.position[2]};
    if (target == "other") return otherEye;
    return {otherEye[0], otherEye[1] + 0.3, otherEye[2]};
  }
  const double heading = facingHeading(scene, agent);
  auto aside = [&](double degrees, double distance, double drop) -> std::array<double, 3> {
    // Positive degrees turn to the looker's left (counter-clockwise seen from above, y up).
    const double h = heading + degrees * std::numbers::pi / 180;
    return {eye[0] + distance * std::sin(h), eye[1] - drop, eye[2] + distance * std::cos(h)};
  };
  if (target == "away-left") return aside(40, 2.0, 0.2);
  if (target == "away-right") return aside(-40, 2.0, 0.2);
  if (target == "down") return aside(0, 1.0, 0.8);
  throw Error("unknown gaze target '" + target + "'");
}

double facingHeading(const scene::Scene& scene, const std::string& agent) {
  const scene::Agent& me = scene.agent(agent);
  if (me.facingDegrees) return *me.facingDegrees * std::numbers::pi / 180;
  const std::array<double, 3> centre = scene.facingPoint(agent);
  return std::atan2(centre[0] - me.position[0], centre[2] - me.position[2]);
}

double gazeMoveDuration(const std::string& from, const std::string& to) {
  if (from == to) return 0.1;
  const bool small = (from == "other" && to == "up") || (from == "up" && to == "other");
  return small ? 0.2 : 0.35;
}

}  // namespace animconv::behavior
