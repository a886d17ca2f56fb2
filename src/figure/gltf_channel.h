#pragma once
// One animation channel of a glTF model: a node's path (rotation, translation, weights)
// sampled linearly at the input accessor's times, as animation.glb carries every track.
#include <string>

#include <tiny_gltf.h>

namespace animconv::figure {

inline void addLinearChannel(tinygltf::Animation& anim, int node, const std::string& path, int input, int output) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = "LINEAR";
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  anim.channels.push_back(channel);
}

}  // namespace animconv::figure
