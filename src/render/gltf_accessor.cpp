#include "render/gltf_accessor.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace animconv::render {

namespace {

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

// One component at `p`, as a float (normalized integers map to [0, 1] or [-1, 1]).
float componentAt(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<float>(v);
    }
    default: return 0.0f;
  }
}

const unsigned char* viewData(const tinygltf::Model& model, int view, size_t offset, size_t bytes,
                              const std::string& what) {
  if (view < 0 || view >= static_cast<int>(model.bufferViews.size()))
    throw InputError(what + ": accessor names no valid bufferView");
  const auto& bv = model.bufferViews[static_cast<size_t>(view)];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(what + ": bufferView names no valid buffer");
  const auto& buf = model.buffers[static_cast<size_t>(bv.buffer)].data;
  if (bv.byteOffset + offset + bytes > buf.size() || offset + bytes > bv.byteLength)
    throw InputError(what + ": accessor reaches past the end of its buffer");
  return buf.data() + bv.byteOffset + offset;
}

}  // namespace

std::vector<float> readFloatAccessor(const tinygltf::Model& model, int index, int components,
                                     const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(what + ": no accessor " + std::to_string(index));
  const auto& acc = model.accessors[static_cast<size_t>(index)];
  if (componentsOf(acc.type) != components)
    throw InputError(what + ": expected " + std::to_string(components) + " components per element");
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (csize <= 0) throw InputError(what + ": unsupported component type");
  const size_t count = acc.count;
  std::vector<float> out(count * static_cast<size_t>(components), 0.0f);
  if (acc.bufferView >= 0) {
    const size_t elem = static_cast<size_t>(csize * components);
    const auto& bv = model.bufferViews[static_cast<size_t>(acc.bufferView)];
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    const size_t span = count ? stride * (count - 1) + elem : 0;
    const unsigned char* base = viewData(model, acc.bufferView, acc.byteOffset, span, what);
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            componentAt(base + i * stride + static_cast<size_t>(c * csize), acc.componentType, acc.normalized);
  }
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    const size_t n = static_cast<size_t>(sp.count);
    const int isize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(sp.indices.componentType));
    const unsigned char* idx =
        viewData(model, sp.indices.bufferView, static_cast<size_t>(sp.indices.byteOffset), n * isize, what);
    const size_t elem = static_cast<size_t>(csize * components);
    const unsigned char* val =
        viewData(model, sp.values.bufferView, static_cast<size_t>(sp.values.byteOffset), n * elem, what);
    for (size_t k = 0; k < n; ++k) {
      const auto i = static_cast<size_t>(componentAt(idx + k * isize, sp.indices.componentType, false));
      if (i >= count) throw InputError(what + ": sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            componentAt(val + k * elem + static_cast<size_t>(c * csize), acc.componentType, acc.normalized);
    }
  }
  return out;
}

std::vector<uint32_t> readIndexAccessor(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(what + ": no accessor " + std::to_string(index));
  const auto& acc = model.accessors[static_cast<size_t>(index)];
  if (acc.type != TINYGLTF_TYPE_SCALAR) throw InputError(what + ": indices must be scalars");
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw InputError(what + ": indices must be unsigned integers");
  const auto& bv = model.bufferViews.at(static_cast<size_t>(std::max(acc.bufferView, 0)));
  const size_t stride = bv.byteStride ? bv.byteStride : static_cast<size_t>(csize);
  const size_t span = acc.count ? stride * (acc.count - 1) + static_cast<size_t>(csize) : 0;
  const unsigned char* base = viewData(model, acc.bufferView, acc.byteOffset, span, what);
  std::vector<uint32_t> out(acc.count);
  for (size_t i = 0; i < acc.count; ++i)
    out[i] = static_cast<uint32_t>(componentAt(base + i * stride, acc.componentType, false));
  return out;
}

}  // namespace animconv::render
