#include "figure/gltf_buffer.h"

#include <algorithm>
#include <limits>

namespace animconv::figure {

GltfBuffer::GltfBuffer(tinygltf::Model& model) : model_(model) {
  if (model_.buffers.empty()) model_.buffers.emplace_back();
}

void GltfBuffer::align() {
  while (bytes().size() % 4) bytes().push_back(0);
}

int GltfBuffer::view(const void* data, size_t size, int target) {
  align();
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = bytes().size();
  v.byteLength = size;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  bytes().insert(bytes().end(), p, p + size);
  model_.bufferViews.push_back(v);
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfBuffer::accessor(const void* data, size_t size, int componentType, int type, size_t count, int target) {
  tinygltf::Accessor a;
  a.bufferView = view(data, size, target);
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  model_.accessors.push_back(a);
  return static_cast<int>(model_.accessors.size()) - 1;
}

int GltfBuffer::boundedFloats(const std::vector<float>& values, int type, int components, int target) {
  const auto n = static_cast<size_t>(components);
  const int index = accessor(values.data(), values.size() * sizeof(float), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                             values.size() / n, target);
  auto& a = model_.accessors.back();
  a.minValues.assign(n, std::numeric_limits<float>::max());
  a.maxValues.assign(n, -std::numeric_limits<float>::max());
  for (size_t i = 0; i < values.size(); ++i) {
    a.minValues[i % n] = std::min(a.minValues[i % n], static_cast<double>(values[i]));
    a.maxValues[i % n] = std::max(a.maxValues[i % n], static_cast<double>(values[i]));
  }
  return index;
}

}  // namespace animconv::figure
