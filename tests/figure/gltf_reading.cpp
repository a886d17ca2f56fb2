#include "gltf_reading.h"

#include <cstring>
#include <stdexcept>

namespace animconv::figure::gltfread {

namespace {
const unsigned char* dataOf(const tinygltf::Model& m, const tinygltf::Accessor& a) {
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  return m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
}
}  // namespace

std::vector<glm::vec3> readVec3(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw std::runtime_error("expected a float VEC3 accessor");
  std::vector<glm::vec3> out(a.count);
  std::memcpy(out.data(), dataOf(m, a), a.count * sizeof(glm::vec3));
  return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  std::vector<uint32_t> out(a.count);
  const unsigned char* p = dataOf(m, a);
  for (size_t i = 0; i < a.count; ++i) {
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      uint16_t v;
      std::memcpy(&v, p + 2 * i, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p + 4 * i, 4);
    }
  }
  return out;
}

const tinygltf::Primitive& primitiveOf(const tinygltf::Model& m, int node, const std::string& material) {
  const tinygltf::Mesh& mesh = m.meshes[size_t(m.nodes[size_t(node)].mesh)];
  for (const tinygltf::Primitive& p : mesh.primitives)
    if (m.materials[size_t(p.material)].name == material) return p;
  throw std::runtime_error("no primitive of material " + material);
}

}  // namespace animconv::figure::gltfread
