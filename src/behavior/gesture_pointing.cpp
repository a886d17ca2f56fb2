#include "behavior/gesture_pointing.h"

#include <cmath>
#include <numbers>

#include "behavior/gaze_targets.h"

namespace animconv::behavior {

std::string lateralForBearing(double degrees) {
  if (degrees > 45) return "far-left";
  if (degrees > 15) return "left";
  if (degrees >= -15) return "center";
  if (degrees >= -45) return "right";
  return "far-right";
}

std::map<std::string, GesturePrototype> pointingGestures(const scene::Scene& scene, const std::string& gesturer) {
  const scene::Agent& me = scene.agent(gesturer);
  const double heading = facingHeading(scene, gesturer);
  std::map<std::string, GesturePrototype> out;
  for (const scene::Agent* other : scene.others(gesturer)) {
    double bearing = std::atan2(other->position[0] - me.position[0], other->position[2] - me.position[2]) - heading;
    bearing = std::remainder(bearing, 2 * std::numbers::pi) * 180 / std::numbers::pi;
    const std::string lateral = lateralForBearing(bearing);
    const bool left = lateral == "far-left" || lateral == "left";
    const std::string side = lateral == "center" ? "" : left ? "-left" : "-right";
    GesturePrototype p;
    p.conceptName = other->name;
    p.type = "deictic";
    p.hands = left ? "left" : "right";
    p.meaning = "the index finger points at " + other->name;
    p.strokeDuration = 0.4;
    p.strokePeak = 0.6;
    HandPose from{"chest", "slightly-forward", lateral, "forward" + side, "down", "point"};
    HandPose to{"chest", "far", lateral, "forward" + side, "down", "point"};
    StrokeKey start, end;
    start.at = 0;
    end.at = 1;
    (left ? start.left : start.right) = from;
    (left ? end.left : end.right) = to;
    p.trajectory = {start, end};
    out.emplace(other->name, std::move(p));
  }
  return out;
}

}  // namespace animconv::behavior
