#include "figure/mesh.h"

#include <glm/geometric.hpp>

namespace animconv::figure {

void MeshPart::append(const MeshPart& other) {
  const auto base = static_cast<uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3& a = positions[indices[t]];
    const glm::vec3& b = positions[indices[t + 1]];
    const glm::vec3& c = positions[indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k) normals[indices[t + k]] += n;
  }
  for (auto& n : normals) {
    const float len = glm::length(n);
    n = len > 1e-20f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

void finishClosedSurface(MeshPart& part) {
  double volume = 0.0;
  for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    const glm::vec3& a = part.positions[part.indices[t]];
    const glm::vec3& b = part.positions[part.indices[t + 1]];
    const glm::vec3& c = part.positions[part.indices[t + 2]];
    volume += glm::dot(a, glm::cross(b, c));
  }
  if (volume < 0.0) {
    for (size_t t = 0; t + 2 < part.indices.size(); t += 3) std::swap(part.indices[t + 1], part.indices[t + 2]);
  }
  part.normals = smoothNormals(part.positions, part.indices);
}

}  // namespace animconv::figure
