#pragma once
// Deictics toward the others present (§4.2: spatializeable content gets a deictic): for each
// other agent of the scene, a pointing gesture in the gesturer's space toward where that agent
// stands, seen from the gesturer's facing. The hand on that side points (the right one
// straight ahead); the lateral word follows the agent's bearing.
#include <map>
#include <string>

#include "behavior/gesture_dictionary.h"
#include "scene/scene.h"

namespace animconv::behavior {

// The lateral word of the gesture space for a bearing in degrees, positive to the gesturer's left.
std::string lateralForBearing(double degrees);

// The deictic toward each other agent, by name.
std::map<std::string, GesturePrototype> pointingGestures(const scene::Scene& scene, const std::string& gesturer);

}  // namespace animconv::behavior
