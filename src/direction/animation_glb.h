#pragma once
// Reading animation.glb, the animate stage's output, for the stages after it (direct,
// export): one error sentence naming the file and the command that writes it.
#include <tiny_gltf.h>

#include <filesystem>

namespace animconv::direction {

tinygltf::Model readAnimationGlb(const std::filesystem::path& glb);

}  // namespace animconv::direction
