#include "render/mesh.h"

#include "figure/mesh.h"

namespace animconv::render {

void addNormalDeltas(Mesh& mesh) {
  std::vector<glm::vec3> rest;
  for (auto& target : mesh.targets) {
    if (!target.normalDeltas.empty() || target.positionDeltas.size() != mesh.positions.size()) continue;
    if (rest.empty()) rest = figure::smoothNormals(mesh.positions, mesh.indices);
    std::vector<glm::vec3> moved = mesh.positions;
    for (size_t i = 0; i < moved.size(); ++i) moved[i] += target.positionDeltas[i];
    target.normalDeltas = figure::smoothNormals(moved, mesh.indices);
    for (size_t i = 0; i < moved.size(); ++i) target.normalDeltas[i] -= rest[i];
  }
}

}  // namespace animconv::render
