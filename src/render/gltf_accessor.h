#pragma once
// Reading glTF accessors (tinygltf models) into flat arrays, with strides, normalized
// integers and sparse accessors as the glTF 2.0 specification (§3.6) defines them.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace animconv::render {

// Every element's components as floats, element after element (count * components values).
// `what` names the accessor in errors ("mesh 'head' POSITION").
std::vector<float> readFloatAccessor(const tinygltf::Model& model, int accessor, int components,
                                     const std::string& what);

// An index accessor (unsigned byte, short or int) as 32-bit indices.
std::vector<uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessor,
                                        const std::string& what);

}  // namespace animconv::render
