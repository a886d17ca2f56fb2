#pragma once
// Reading a figure's mesh data back from its glTF model, for the tests.
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <tiny_gltf.h>

namespace animconv::figure::gltfread {

std::vector<glm::vec3> readVec3(const tinygltf::Model& m, int accessor);
std::vector<uint32_t> readIndices(const tinygltf::Model& m, int accessor);
// The primitive of a node's mesh with the given material; throws if there is none.
const tinygltf::Primitive& primitiveOf(const tinygltf::Model& m, int node, const std::string& material);

}  // namespace animconv::figure::gltfread
