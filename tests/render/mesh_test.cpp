// A morph target's normals: the change it makes to the smooth normals, by the figure's rule.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "figure/mesh.h"
#include "render/mesh.h"

using namespace animconv;

namespace {

// A bumpy 5 x 5 grid split into triangles of unequal areas and angles, where weighting a
// vertex's triangles by area or by angle gives different normals.
render::Mesh bumpyGrid() {
  render::Mesh m;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      m.positions.emplace_back(0.1f * x + 0.03f * (y % 2), 0.1f * y, 0.04f * std::sin(1.7f * x + 0.9f * y));
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint32_t a = y * 5 + x, b = a + 1, c = a + 5, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  m.normals = figure::smoothNormals(m.positions, m.indices);  // as the figure writes them
  return m;
}

}  // namespace

TEST_CASE("a target turns only the normals of the triangles it moves", "[render]") {
  render::Mesh m = bumpyGrid();
  render::MorphTarget lift;
  lift.positionDeltas.assign(m.positions.size(), glm::vec3(0.0f));
  lift.positionDeltas[12] = {0, 0, 0.05f};  // the middle vertex rises
  m.targets.push_back(lift);
  render::addNormalDeltas(m);
  const auto& deltas = m.targets[0].normalDeltas;
  REQUIRE(deltas.size() == m.positions.size());

  std::set<uint32_t> ring;  // the other vertices of the triangles around vertex 12
  for (size_t t = 0; t < m.indices.size(); t += 3)
    if (m.indices[t] == 12 || m.indices[t + 1] == 12 || m.indices[t + 2] == 12)
      ring.insert({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
  ring.erase(12);  // an area-weighted normal does not follow its own vertex: the fan's vector area is the ring's
  for (uint32_t i = 0; i < deltas.size(); ++i) {
    INFO("vertex " << i);
    if (ring.count(i)) CHECK(glm::length(deltas[i]) > 1e-4f);
    else if (i != 12) CHECK(deltas[i] == glm::vec3(0.0f));
  }

  // At full weight the blended normal is the smooth normal of the moved surface.
  std::vector<glm::vec3> moved = m.positions;
  moved[12] += lift.positionDeltas[12];
  const std::vector<glm::vec3> expected = figure::smoothNormals(moved, m.indices);
  for (uint32_t i = 0; i < deltas.size(); ++i) {
    const glm::vec3 n = glm::normalize(m.normals[i] + deltas[i]);
    CHECK(glm::dot(n, expected[i]) == Approx(1.0f).margin(1e-5));
  }
}

TEST_CASE("a target that carries its own normals keeps them", "[render]") {
  render::Mesh m = bumpyGrid();
  render::MorphTarget own;
  own.positionDeltas.assign(m.positions.size(), glm::vec3(0.0f));
  own.normalDeltas.assign(m.positions.size(), glm::vec3(0, 0.5f, 0));
  m.targets.push_back(own);
  render::addNormalDeltas(m);
  CHECK(m.targets[0].normalDeltas[3] == glm::vec3(0, 0.5f, 0));
}
