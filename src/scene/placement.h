#pragma once
// Where the figures stand and the props sit: two agents too close to each other, or a prop
// in a figure's place, would render inside each other. A figure's place is a circle on the
// floor around the agent's position, as wide as its shoulders, from the floor to its height;
// the figure models give those measures (motion::loadFigures), the scene the positions.
#include <vector>

#include "scene/scene.h"

namespace animconv::scene {

struct FigurePlace {
  double radius = 0.25;  // metres: half the figure's shoulder width
  double height = 1.8;   // metres
};

// Throws a located Error at the agent's or the prop's position. `places` has one entry per
// agent, in the scene's order.
void checkPlacement(const Scene& scene, const std::vector<FigurePlace>& places);

}  // namespace animconv::scene
