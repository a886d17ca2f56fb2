#include "render/set_builder.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "render/shading.h"

namespace animconv::render {

namespace {

glm::vec3 vec(const scene::Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// A rectangle from corner `o` spanned by `u` and `v`, facing u x v.
Mesh quadMesh(glm::vec3 o, glm::vec3 u, glm::vec3 v, const Material& m) {
  Mesh mesh;
  mesh.positions = {o, o + u, o + u + v, o + v};
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  mesh.normals.assign(4, n);
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.uvw = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.material = m;
  return mesh;
}

void append(Mesh& into, const Mesh& part) {
  const auto base = static_cast<uint32_t>(into.positions.size());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  into.uvw.insert(into.uvw.end(), part.uvw.begin(), part.uvw.end());
  for (uint32_t i : part.indices) into.indices.push_back(base + i);
}

}  // namespace

Mesh boxMesh(glm::vec3 base, glm::vec3 size, float degrees, const Material& material) {
  const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  auto place = [&](glm::vec3 unit) {  // unit cube corner in [0,1]^3 -> world
    const glm::vec3 local = (unit - glm::vec3(0.5f, 0.0f, 0.5f)) * size;
    return base + glm::vec3(c * local.x + s * local.z, local.y, -s * local.x + c * local.z);
  };
  Mesh box;
  box.material = material;
  // Six faces, each with its own four corners so the normals stay flat.
  const glm::vec3 faces[6][4] = {
      {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}, {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}},
      {{1, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},
      {{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
  };
  for (const auto& f : faces) {
    Mesh q;
    for (const auto& corner : f) {
      q.positions.push_back(place(corner));
      q.uvw.push_back(corner);
    }
    const glm::vec3 n = glm::normalize(glm::cross(q.positions[1] - q.positions[0], q.positions[3] - q.positions[0]));
    q.normals.assign(4, n);
    q.indices = {0, 1, 2, 0, 2, 3};
    append(box, q);
  }
  return box;
}

std::vector<Mesh> buildSet(const scene::Stage& stage) {
  std::vector<Mesh> set;
  const float d = static_cast<float>(stage.wallDistance);
  const float halfWidth = 10.0f, height = 4.0f;
  set.push_back(quadMesh({-halfWidth, 0, 12.0f}, {2 * halfWidth, 0, 0}, {0, 0, -12.0f - d},
                         materialForPart("floor", vec(stage.floorColor))));
  set.push_back(quadMesh({-halfWidth, 0, -d}, {2 * halfWidth, 0, 0}, {0, height, 0},
                         materialForPart("wall", vec(stage.wallColor))));
  set.push_back(boxMesh({0, 0, -d + 0.01f}, {2 * halfWidth, 0.12f, 0.02f}, 0,
                        materialForPart("baseboard", vec(stage.wallColor) * 0.45f)));
  for (const auto& p : stage.props) {
    const glm::vec3 pos = vec(p.position), size = vec(p.size), color = vec(p.color);
    const auto deg = static_cast<float>(p.rotationDegrees);
    if (p.kind == "counter") {
      // The teller's counter: a cabinet under a slightly overhanging, lighter top.
      const float top = std::min(0.04f, size.y * 0.2f);
      set.push_back(boxMesh(pos, {size.x, size.y - top, size.z}, deg, materialForPart("counter", color)));
      set.push_back(boxMesh(pos + glm::vec3(0, size.y - top, 0), {size.x + 0.06f, top, size.z + 0.06f}, deg,
                            materialForPart("counter", glm::min(color * 1.35f, glm::vec3(1.0f)))));
    } else {
      set.push_back(boxMesh(pos, size, deg, materialForPart(p.kind, color)));
    }
  }
  return set;
}

}  // namespace animconv::render
