#include "export/gltf_buffer.h"

#include <algorithm>
#include <cstring>

namespace animconv::gltf_export {

namespace {

int addView(tinygltf::Model& m, const void* data, size_t bytes, int target) {
  if (m.buffers.empty()) m.buffers.emplace_back();
  auto& buffer = m.buffers[0].data;
  buffer.resize((buffer.size() + 3) & ~size_t{3}, 0);  // every view starts 4-byte aligned
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  buffer.insert(buffer.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& m, int view, int componentType, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

}  // namespace

int addVec3(tinygltf::Model& m, const std::vector<glm::vec3>& values, int target, bool bounds) {
  const int view = addView(m, values.data(), values.size() * sizeof(glm::vec3), target);
  const int a = addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, values.size());
  if (bounds && !values.empty()) {
    glm::vec3 lo = values[0], hi = values[0];
    for (const auto& v : values) lo = glm::min(lo, v), hi = glm::max(hi, v);
    m.accessors[static_cast<size_t>(a)].minValues = {lo.x, lo.y, lo.z};
    m.accessors[static_cast<size_t>(a)].maxValues = {hi.x, hi.y, hi.z};
  }
  return a;
}

int addQuat(tinygltf::Model& m, const std::vector<glm::quat>& values) {
  std::vector<float> xyzw;
  for (const auto& q : values) xyzw.insert(xyzw.end(), {q.x, q.y, q.z, q.w});
  const int view = addView(m, xyzw.data(), xyzw.size() * sizeof(float), 0);
  return addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, values.size());
}

int addIndices(tinygltf::Model& m, const std::vector<uint32_t>& indices) {
  const int view = addView(m, indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
}

}  // namespace animconv::gltf_export
