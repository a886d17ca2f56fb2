#pragma once
// The line of interest (the 180-degree rule): the line on the floor between the speaker and
// the addressee. Every camera stays on one side of it, the side away from the back wall
// (the set's wall is at -z), so the agents keep their places on the screen across cuts.
#include <cstddef>
#include <utility>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace animconv::direction {

// The agents whose line spans a group: the two standing farthest apart (a dyad's two; the
// earlier pair in the scene's order on a tie).
std::pair<size_t, size_t> widestPair(const scene::Scene& scene);

// The unit floor direction, perpendicular to the line from a to b, that points to the
// cameras' side: away from the back wall (+z), or +x when the line runs along z.
glm::vec3 cameraSide(glm::vec3 a, glm::vec3 b);

// How far p lies on the cameras' side of the line from a to b, in metres (negative: across it).
float distanceOnCameraSide(glm::vec3 a, glm::vec3 b, glm::vec3 p);

}  // namespace animconv::direction
