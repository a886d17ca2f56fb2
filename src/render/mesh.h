#pragma once
// A triangle mesh as the renderer keeps it: positions, smooth vertex normals and a material,
// in the mesh's own frame. One mesh becomes one Embree geometry.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::render {

// How a surface reflects light; chosen from the material's part name (docs/figure.md).
struct Material {
  std::string name;              // "skin", "iris", "counter", ...
  glm::vec3 albedo{0.5f};        // linear diffuse colour
  float specular = 0.04f;        // strength of the soft highlight
  float shininess = 16.0f;       // Blinn-Phong exponent: low = soft, high = a glint
  float checkPattern = 0.0f;     // 1: the printed lines of a bank check (prop "check")
};

struct MorphTarget {
  std::vector<glm::vec3> positionDeltas;  // empty or one per vertex
  std::vector<glm::vec3> normalDeltas;    // empty or one per vertex
  std::vector<uint32_t> moved;            // the vertices it moves or turns (RenderScene fills it)
};

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;         // one per vertex, unit length
  std::vector<uint32_t> indices;          // three per triangle
  std::vector<glm::vec3> uvw;             // optional: local coordinates for procedural patterns
  Material material;
  std::vector<MorphTarget> targets;       // blend shapes (the face), empty for rigid segments
};

// Gives every target that carries no normals the change it makes to the smooth normals, so a
// frame blends normals like positions (glTF 2.0 §3.7.2.2) instead of recomputing them. The
// change is taken between the figure's smoothing rule (figure/mesh.h) at rest and moved, so
// a vertex whose triangles the target leaves alone keeps its normal exactly.
void addNormalDeltas(Mesh& mesh);

}  // namespace animconv::render
