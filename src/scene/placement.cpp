#include "scene/placement.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

namespace animconv::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The distance on the floor from (x, z) to the prop's footprint, a rectangle turned about y
// as the renderer turns it (render/set_builder.cpp): 0 inside.
double distanceToFootprint(const Prop& p, double x, double z) {
  const double a = p.rotationDegrees * kPi / 180, c = std::cos(a), s = std::sin(a);
  const double dx = x - p.position[0], dz = z - p.position[2];
  // The inverse of world = base + (c*lx + s*lz, -s*lx + c*lz).
  const double lx = c * dx - s * dz, lz = s * dx + c * dz;
  const double ox = std::max(std::abs(lx) - p.size[0] / 2, 0.0), oz = std::max(std::abs(lz) - p.size[2] / 2, 0.0);
  return std::hypot(ox, oz);
}

}  // namespace

void checkPlacement(const Scene& scene, const std::vector<FigurePlace>& places) {
  for (size_t j = 1; j < scene.agents.size(); ++j)
    for (size_t i = 0; i < j; ++i) {
      const Agent &a = scene.agents[i], &b = scene.agents[j];
      const double d = std::hypot(a.position[0] - b.position[0], a.position[2] - b.position[2]);
      const double need = places[i].radius + places[j].radius;
      if (d < need)
        scene.fail("/agents/" + std::to_string(j) + "/position",
                   fmt::format("{:.2f} m from {} on the floor: the two figures would stand inside each other "
                               "(their places need {:.2f} m between the agents)",
                               d, a.name, need));
    }
  for (size_t k = 0; k < scene.stage.props.size(); ++k) {
    const Prop& p = scene.stage.props[k];
    for (size_t i = 0; i < scene.agents.size(); ++i) {
      const Agent& a = scene.agents[i];
      const bool apart = p.position[1] >= a.position[1] + places[i].height || p.position[1] + p.size[1] <= a.position[1];
      if (apart || distanceToFootprint(p, a.position[0], a.position[2]) >= places[i].radius) continue;
      scene.fail("/stage/props/" + std::to_string(k) + "/position",
                 fmt::format("the {} stands in {}'s place (within {:.2f} m of [{}, {}, {}]): the figure would "
                             "render inside it",
                             p.kind, a.name, places[i].radius, a.position[0], a.position[1], a.position[2]));
    }
  }
}

}  // namespace animconv::scene
