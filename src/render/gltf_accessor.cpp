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

// No element count of the pipeline's files comes near it; a larger one is a damaged file,
// refused before anything is allocated for it.
constexpr size_t kMaxElements = size_t{1} << 26;

const tinygltf::BufferView& bufferViewOf(const tinygltf::Model& model, int view, const std::string& what) {
  if (view < 0 || view >= static_cast<int>(model.bufferViews.size()))
    throw InputError(what + ": bufferView " + std::to_string(view) + " does not exist (the file has " +
                     std::to_string(model.bufferViews.size()) + ")");
  return model.bufferViews[static_cast<size_t>(view)];
}

// `bytes` from `offset` in a bufferView, all inside it and inside its buffer (sizes from the
// file are compared without overflow).
const unsigned char* viewData(const tinygltf::Model& model, int view, size_t offset, size_t bytes,
                              const std::string& what) {
  const auto& bv = bufferViewOf(model, view, what);
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(what + ": bufferView " + std::to_string(view) + " names buffer " + std::to_string(bv.buffer) +
                     ", which does not exist");
  const auto& buf = model.buffers[static_cast<size_t>(bv.buffer)].data;
  if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset || offset > bv.byteLength ||
      bytes > bv.byteLength - offset)
    throw InputError(what + ": reaches past the end of bufferView " + std::to_string(view) + " or its buffer");
  return buf.data() + bv.byteOffset + offset;
}

// The bytes `count` elements of `elem` bytes take at `stride`, or an error when they cannot fit.
size_t spanOf(size_t count, size_t stride, size_t elem, const std::string& what) {
  if (count > kMaxElements) throw InputError(what + ": " + std::to_string(count) + " elements, more than any file has");
  if (stride && stride < elem) throw InputError(what + ": byteStride " + std::to_string(stride) + " is shorter than an element");
  return count ? stride * (count - 1) + elem : 0;
}

}  // namespace

std::vector<float> readFloatAccessor(const tinygltf::Model& model, int index, int components,
                                     const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")");
  const std::string where = what + ": accessor " + std::to_string(index);
  const auto& acc = model.accessors[static_cast<size_t>(index)];
  if (componentsOf(acc.type) != components)
    throw InputError(where + ": expected " + std::to_string(components) + " components per element");
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (csize <= 0) throw InputError(where + ": unsupported component type " + std::to_string(acc.componentType));
  const size_t count = acc.count;
  const size_t elem = static_cast<size_t>(csize * components);
  spanOf(count, 0, elem, where);
  std::vector<float> out(count * static_cast<size_t>(components), 0.0f);
  if (acc.bufferView >= 0) {
    const auto& bv = bufferViewOf(model, acc.bufferView, where);
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    const size_t span = spanOf(count, stride, elem, where);
    const unsigned char* base = viewData(model, acc.bufferView, acc.byteOffset, span, where);
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            componentAt(base + i * stride + static_cast<size_t>(c * csize), acc.componentType, acc.normalized);
  }
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    if (sp.count < 0) throw InputError(where + ": a negative sparse count");
    const size_t n = static_cast<size_t>(sp.count);
    if (sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      throw InputError(where + ": sparse indices must be unsigned integers");
    const auto isize = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(sp.indices.componentType)));
    const unsigned char* idx = viewData(model, sp.indices.bufferView, static_cast<size_t>(sp.indices.byteOffset),
                                        spanOf(n, isize, isize, where), where);
    const unsigned char* val = viewData(model, sp.values.bufferView, static_cast<size_t>(sp.values.byteOffset),
                                        spanOf(n, elem, elem, where), where);
    for (size_t k = 0; k < n; ++k) {
      const auto i = static_cast<size_t>(componentAt(idx + k * isize, sp.indices.componentType, false));
      if (i >= count) throw InputError(where + ": sparse index " + std::to_string(i) + " is past its " +
                                       std::to_string(count) + " elements");
      for (int c = 0; c < components; ++c)
        out[i * components + c] =
            componentAt(val + k * elem + static_cast<size_t>(c * csize), acc.componentType, acc.normalized);
    }
  }
  return out;
}

std::vector<uint32_t> readIndexAccessor(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                     std::to_string(model.accessors.size()) + ")");
  const std::string where = what + ": accessor " + std::to_string(index);
  const auto& acc = model.accessors[static_cast<size_t>(index)];
  if (acc.type != TINYGLTF_TYPE_SCALAR) throw InputError(where + ": indices must be scalars");
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw InputError(where + ": indices must be unsigned integers");
  const auto& bv = bufferViewOf(model, acc.bufferView, where);
  const size_t stride = bv.byteStride ? bv.byteStride : static_cast<size_t>(csize);
  const size_t span = spanOf(acc.count, stride, static_cast<size_t>(csize), where);
  const unsigned char* base = viewData(model, acc.bufferView, acc.byteOffset, span, where);
  std::vector<uint32_t> out(acc.count);
  for (size_t i = 0; i < acc.count; ++i)
    out[i] = static_cast<uint32_t>(componentAt(base + i * stride, acc.componentType, false));
  return out;
}

}  // namespace animconv::render
