#pragma once
// Appends binary data to a glTF model's one buffer, as the figure models, animation.glb and
// the tests' synthetic clips write it: each view 4-byte aligned, in the order written, so the
// bytes depend only on what is written.
#include <cstddef>
#include <vector>

#include <tiny_gltf.h>

namespace animconv::figure {

class GltfBuffer {
 public:
  // Adds the buffer when the model has none.
  explicit GltfBuffer(tinygltf::Model& model);

  std::vector<unsigned char>& bytes() { return model_.buffers[0].data; }
  // Pads the buffer to a multiple of 4 bytes, where a view may start.
  void align();

  // A buffer view over a copy of `size` bytes of `data`; target is TINYGLTF_TARGET_* or 0.
  int view(const void* data, size_t size, int target = 0);
  // An accessor of `count` elements of `type` (TINYGLTF_TYPE_*) and `componentType` over a new
  // view of `size` bytes.
  int accessor(const void* data, size_t size, int componentType, int type, size_t count, int target = 0);
  // A float accessor with each component's minimum and maximum, which glTF requires of
  // positions and of samplers' inputs.
  int boundedFloats(const std::vector<float>& values, int type, int components, int target = 0);

 private:
  tinygltf::Model& model_;
};

}  // namespace animconv::figure
