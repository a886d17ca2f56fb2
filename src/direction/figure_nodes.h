#pragma once
// The figures of animation.glb as its nodes hold them (docs/motion.md): a top node per agent,
// named by the agent, its joints "<agent>/<joint>" below it, each with a rest TRS and a channel
// keyed at every frame. Read once into what posing a frame needs.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "direction/bounds.h"

namespace animconv::direction {

// The node hierarchy: each node's parent, and an order that visits parents first.
struct NodeTree {
  std::vector<int> parent;
  std::vector<int> order;
};

// Which agent, and which part of it, each node belongs to: a root is a figure, named after
// its agent; the head from the skull base down, each hand from its wrist.
enum Part { kBody, kHead, kLeftHand, kRightHand };
struct NodeParts {
  std::vector<int> agentOf, partOf;
};

// Every node's translation, rotation and scale: its rest TRS, or a frame's.
struct Trs {
  std::vector<glm::vec3> t, s;
  std::vector<glm::quat> r;
};

// A node's animated channel: one key per frame, as motion writes them.
struct Channel {
  size_t node;
  int path;  // 0 translation, 1 rotation, 2 scale
  std::vector<float> values;
};

struct FigureNodes {
  NodeTree tree;
  NodeParts parts;
  Trs rest;
  std::vector<Channel> animated;
  std::vector<Bounds> local;  // each node's mesh's box in the node's frame; empty without a mesh
};

// Reads the nodes of `m` (read from the file `src`), appending each figure's agent to `agents`
// in node order; throws an InputError naming `src` for a cycle, a node with a matrix, or a
// channel shorter than `frameCount` keys.
FigureNodes readFigureNodes(const tinygltf::Model& m, int64_t frameCount, const std::string& src,
                            std::vector<std::string>& agents);

// The pose at frame `f`: each channel's key of that frame over the pose given.
void applyChannels(Trs& pose, const std::vector<Channel>& channels, int64_t f);

}  // namespace animconv::direction
