#include "direction/animation_glb.h"

#include <string>

#include "core/error.h"

namespace animconv::direction {

tinygltf::Model readAnimationGlb(const std::filesystem::path& glb) {
  const std::string src = glb.string();
  if (!std::filesystem::exists(glb)) throw InputError(src + ": no such file; run 'animconv animate' first");
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&m, &err, &warn, src)) throw InputError(src + ": not a readable glTF binary: " + err);
  return m;
}

}  // namespace animconv::direction
