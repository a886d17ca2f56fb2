#pragma once
// Appending data to a glTF binary's one buffer (a GLB holds a single BIN chunk): each append
// makes an aligned buffer view and an accessor over it, with the min and max glTF requires of
// POSITION and of animation inputs.
#include <cstdint>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

namespace animconv::gltf_export {

// Accessors; `target` is the buffer view's target (0: none, as animation data has).
int addVec3(tinygltf::Model& m, const std::vector<glm::vec3>& values, int target, bool bounds);
int addQuat(tinygltf::Model& m, const std::vector<glm::quat>& values);
int addIndices(tinygltf::Model& m, const std::vector<uint32_t>& indices);

}  // namespace animconv::gltf_export
