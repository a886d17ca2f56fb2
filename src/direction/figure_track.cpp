#include "direction/figure_track.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "core/error.h"
#include "direction/animation_glb.h"

namespace animconv::direction {

void Bounds::add(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
void Bounds::add(const Bounds& b) {
  if (!b.empty()) add(b.lo), add(b.hi);
}
bool Bounds::contains(glm::vec3 p) const {
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}
std::vector<glm::vec3> Bounds::corners() const {
  std::vector<glm::vec3> c;
  for (int i = 0; i < 8; ++i) c.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  return c;
}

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

double extraNumber(const tinygltf::Value& extras, const char* key, double fallback) {
  if (!extras.IsObject() || !extras.Has(key)) return fallback;
  const auto& v = extras.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

std::string extraString(const tinygltf::Value& extras, const char* key) {
  if (!extras.IsObject() || !extras.Has(key) || !extras.Get(key).IsString()) return "";
  return extras.Get(key).Get<std::string>();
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

// The node hierarchy: each node's parent, and an order that visits parents first.
struct NodeTree {
  std::vector<int> parent;
  std::vector<int> order;
};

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

// Which agent, and which part of it, each node belongs to: a root is a figure, named after
// its agent; the head from the skull base down, each hand from its wrist.
enum Part { kBody, kHead, kLeftHand, kRightHand };
struct NodeParts {
  std::vector<int> agentOf, partOf;
};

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

// Every node's translation, rotation and scale: its rest TRS, or a frame's.
struct Trs {
  std::vector<glm::vec3> t, s;
  std::vector<glm::quat> r;
};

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

// A node's animated channel: one key per frame, as motion writes them.
struct Channel {
  size_t node;
  int path;  // 0 translation, 1 rotation, 2 scale
  std::vector<float> values;
};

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

void applyChannels(Trs& pose, const std::vector<Channel>& channels, int64_t f) {
  for (const Channel& c : channels) {
    const float* v = &c.values[static_cast<size_t>(f) * (c.path == 1 ? 4 : 3)];
    if (c.path == 0) pose.t[c.node] = {v[0], v[1], v[2]};
    if (c.path == 1) pose.r[c.node] = glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));
    if (c.path == 2) pose.s[c.node] = {v[0], v[1], v[2]};
  }
}

}  // namespace

size_t FigureTrack::agentIndex(const std::string& name) const {
  for (size_t i = 0; i < agents.size(); ++i)
    if (agents[i] == name) return i;
  throw InputError("animation.glb has no figure named '" + name + "'; run 'animconv animate' again");
}

FigureTrack FigureTrack::load(const std::filesystem::path& glb) {
  const std::string src = glb.string();
  const tinygltf::Model m = readAnimationGlb(glb);

  FigureTrack track;
  track.fps = extraNumber(m.asset.extras, "fps", 30);
  track.frameCount = static_cast<int64_t>(extraNumber(m.asset.extras, "frameCount", 0));
  track.scene = extraString(m.asset.extras, "scene");
  track.hash = extraString(m.asset.extras, "hash");
  if (!(track.fps > 0) || track.frameCount < 1) throw InputError(src + ": asset.extras needs fps and frameCount");

  const size_t n = m.nodes.size();
  const NodeTree tree = nodeTree(m, src);
  const NodeParts parts = nodeParts(m, tree, track.agents);
  const Trs rest = restPose(m, src);
  const std::vector<Channel> animated = channels(m, track.frameCount, src);
  std::vector<Bounds> local(n);
  for (size_t i = 0; i < n; ++i)
    if (m.nodes[i].mesh >= 0) local[i] = meshBounds(m, m.nodes[i].mesh);

  track.frames_.assign(track.agents.size(), std::vector<FigureFrame>(static_cast<size_t>(track.frameCount)));
  Trs pose;
  std::vector<glm::mat4> world(n);
  for (int64_t f = 0; f < track.frameCount; ++f) {
    pose = rest;
    applyChannels(pose, animated, f);
    for (int idx : tree.order) {
      const auto i = static_cast<size_t>(idx);
      const glm::mat4 l = glm::translate(glm::mat4(1.0f), pose.t[i]) * glm::mat4_cast(pose.r[i]) *
                          glm::scale(glm::mat4(1.0f), pose.s[i]);
      world[i] = tree.parent[i] >= 0 ? world[static_cast<size_t>(tree.parent[i])] * l : l;
      FigureFrame& ff = track.frames_[static_cast<size_t>(parts.agentOf[i])][static_cast<size_t>(f)];
      const std::string& name = m.nodes[i].name;
      if (name.ends_with("/sacroiliac")) ff.pelvis = glm::vec3(world[i][3]);
      if (name.ends_with("/vt10")) ff.chest = glm::vec3(world[i][3]);
      if (local[i].empty()) continue;
      Bounds b;
      for (const glm::vec3& c : local[i].corners()) b.add(glm::vec3(world[i] * glm::vec4(c, 1.0f)));
      ff.body.add(b);
      if (parts.partOf[i] == kHead) ff.head.add(b);
      if (parts.partOf[i] == kLeftHand) ff.leftHand.add(b);
      if (parts.partOf[i] == kRightHand) ff.rightHand.add(b);
    }
  }
  return track;
}

}  // namespace animconv::direction
