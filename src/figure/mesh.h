#pragma once
// Triangle meshes the figure is built of. Geometry is built in the figure's rest-pose world
// frame (metres, y up, facing +Z) and moved into a joint's frame when it is written.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::figure {

// One material's share of a segment: a closed, smooth triangle surface. Morph targets are
// position offsets per vertex, one list per target (empty when the part has no targets).
struct MeshPart {
  std::string material;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;
  std::vector<std::vector<glm::vec3>> targetOffsets;

  void append(const MeshPart& other);  // same material; vertex indices are shifted
};

// Area-weighted vertex normals: smooth shading on a welded surface; +y where no triangle of
// any area meets the vertex. The one rule of the program: the figure's NORMAL attributes are
// made by it, and the renderer uses it for a mesh that carries none and for the change a
// morph target makes to the normals, so a face shades alike at rest and under its targets.
std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<uint32_t>& indices);

// Makes the triangles face outwards (positive enclosed volume) and fills the normals.
void finishClosedSurface(MeshPart& part);

}  // namespace animconv::figure
