#include "direction/figure_nodes.h"

#include <cstring>
#include <functional>

#include "core/error.h"

namespace animconv::direction {

namespace {

// The float values of an accessor as motion writes them (tightly packed or strided floats).
std::vector<float> floats(const tinygltf::Model& m, int index, size_t components, const std::string& src) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) throw InputError(src + ": an accessor index is out of range");
  const auto& a = m.accessors[static_cast<size_t>(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.sparse.isSparse || a.bufferView < 0)
    throw InputError(src + ": expected dense float accessors in the animation");
  const auto& view = m.bufferViews[static_cast<size_t>(a.bufferView)];
  const auto& buffer = m.buffers[static_cast<size_t>(view.buffer)];
  const size_t stride = view.byteStride ? view.byteStride : components * sizeof(float);
  const size_t start = view.byteOffset + a.byteOffset;
  if (a.count > 0 && start + (a.count - 1) * stride + components * sizeof(float) > buffer.data.size())
    throw InputError(src + ": an accessor runs past its buffer");
  std::vector<float> out(a.count * components);
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * components], buffer.data.data() + start + i * stride, components * sizeof(float));
  return out;
}

// A mesh's bounds in its node's frame, from its primitives' POSITION min and max (which
// glTF requires).
Bounds meshBounds(const tinygltf::Model& m, int mesh) {
  Bounds b;
  for (const auto& p : m.meshes[static_cast<size_t>(mesh)].primitives) {
    auto it = p.attributes.find("POSITION");
    if (it == p.attributes.end()) continue;
    const auto& a = m.accessors[static_cast<size_t>(it->second)];
    if (a.minValues.size() == 3 && a.maxValues.size() == 3) {
      b.add(glm::vec3(a.minValues[0], a.minValues[1], a.minValues[2]));
      b.add(glm::vec3(a.maxValues[0], a.maxValues[1], a.maxValues[2]));
    }
  }
  return b;
}

NodeTree nodeTree(const tinygltf::Model& m, const std::string& src) {
  const size_t n = m.nodes.size();
  NodeTree tree{std::vector<int>(n, -1), {}};
  for (size_t i = 0; i < n; ++i)
    for (int c : m.nodes[i].children) tree.parent[static_cast<size_t>(c)] = static_cast<int>(i);
  std::function<void(int)> visit = [&](int i) {
    tree.order.push_back(i);
    for (int c : m.nodes[static_cast<size_t>(i)].children) visit(c);
  };
  for (size_t i = 0; i < n; ++i)
    if (tree.parent[i] < 0) visit(static_cast<int>(i));
  if (tree.order.size() != n) throw InputError(src + ": the node hierarchy has a cycle");
  return tree;
}

NodeParts nodeParts(const tinygltf::Model& m, const NodeTree& tree, std::vector<std::string>& agents) {
  const size_t n = m.nodes.size();
  NodeParts parts{std::vector<int>(n, -1), std::vector<int>(n, kBody)};
  for (int idx : tree.order) {
    const auto i = static_cast<size_t>(idx);
    const auto& node = m.nodes[i];
    const int p = tree.parent[i];
    if (p < 0) {
      parts.agentOf[i] = static_cast<int>(agents.size());
      agents.push_back(node.name);
      continue;
    }
    parts.agentOf[i] = parts.agentOf[static_cast<size_t>(p)];
    parts.partOf[i] = parts.partOf[static_cast<size_t>(p)];
    const std::string joint = node.name.substr(node.name.find('/') + 1);
    if (joint == "skullbase") parts.partOf[i] = kHead;
    if (joint == "l_radiocarpal") parts.partOf[i] = kLeftHand;
    if (joint == "r_radiocarpal") parts.partOf[i] = kRightHand;
  }
  return parts;
}

Trs restPose(const tinygltf::Model& m, const std::string& src) {
  const size_t n = m.nodes.size();
  Trs rest{std::vector<glm::vec3>(n, glm::vec3(0.0f)), std::vector<glm::vec3>(n, glm::vec3(1.0f)),
           std::vector<glm::quat>(n, glm::quat(1, 0, 0, 0))};
  for (size_t i = 0; i < n; ++i) {
    const auto& node = m.nodes[i];
    if (!node.matrix.empty()) throw InputError(src + ": node '" + node.name + "' has a matrix; expected TRS");
    if (node.translation.size() == 3) rest.t[i] = {node.translation[0], node.translation[1], node.translation[2]};
    if (node.rotation.size() == 4)
      rest.r[i] = glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                            static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    if (node.scale.size() == 3) rest.s[i] = {node.scale[0], node.scale[1], node.scale[2]};
  }
  return rest;
}

std::vector<Channel> channels(const tinygltf::Model& m, int64_t frameCount, const std::string& src) {
  std::vector<Channel> out;
  for (const auto& anim : m.animations)
    for (const auto& ch : anim.channels) {
      const int path = ch.target_path == "translation" ? 0 : ch.target_path == "rotation" ? 1 : ch.target_path == "scale" ? 2 : -1;
      if (path < 0 || ch.target_node < 0) continue;
      const auto& sampler = anim.samplers[static_cast<size_t>(ch.sampler)];
      Channel c{static_cast<size_t>(ch.target_node), path, floats(m, sampler.output, path == 1 ? 4 : 3, src)};
      if (c.values.size() < static_cast<size_t>(frameCount) * (path == 1 ? 4u : 3u))
        throw InputError(src + ": a channel of node '" + m.nodes[c.node].name + "' has fewer keys than frames");
      out.push_back(std::move(c));
    }
  return out;
}

}  // namespace

FigureNodes readFigureNodes(const tinygltf::Model& m, int64_t frameCount, const std::string& src,
                            std::vector<std::string>& agents) {
  FigureNodes nodes;
  nodes.tree = nodeTree(m, src);
  nodes.parts = nodeParts(m, nodes.tree, agents);
  nodes.rest = restPose(m, src);
  nodes.animated = channels(m, frameCount, src);
  nodes.local.resize(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].mesh >= 0) nodes.local[i] = meshBounds(m, m.nodes[i].mesh);
  return nodes;
}

void applyChannels(Trs& pose, const std::vector<Channel>& channels, int64_t f) {
  for (const Channel& c : channels) {
    const float* v = &c.values[static_cast<size_t>(f) * (c.path == 1 ? 4 : 3)];
    if (c.path == 0) pose.t[c.node] = {v[0], v[1], v[2]};
    if (c.path == 1) pose.r[c.node] = glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));
    if (c.path == 2) pose.s[c.node] = {v[0], v[1], v[2]};
  }
}

}  // namespace animconv::direction
