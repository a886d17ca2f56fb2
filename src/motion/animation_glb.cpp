#include "motion/animation_glb.h"

#include <cstring>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/rng.h"
#include "core/time.h"
#include "figure/gltf_buffer.h"
#include "figure/gltf_channel.h"

namespace animconv::motion {

namespace {

constexpr const char* kHashPlaceholder = "0000000000000000";

using figure::addLinearChannel;

// A float accessor of `count` elements of `type` (TINYGLTF_TYPE_*).
int floats(figure::GltfBuffer& bin, const std::vector<float>& values, int type, size_t count) {
  return bin.accessor(values.data(), values.size() * sizeof(float), TINYGLTF_COMPONENT_TYPE_FLOAT, type, count);
}

struct Offsets {
  int node = 0, mesh = 0, accessor = 0, view = 0, material = 0;
  size_t byte = 0;
};

// Copies one figure's glTF into `out` under a new top node named after the agent.
int addFigure(tinygltf::Model& out, const AgentTrack& agent, std::vector<int>& jointNode) {
  const tinygltf::Model& in = agent.figure->gltf;
  if (!in.textures.empty() || !in.images.empty() || !in.skins.empty() || in.buffers.size() > 1)
    throw Error(agent.figure->file.string() + ": animate copies untextured, unskinned figures with one buffer");
  figure::GltfBuffer bin(out);
  bin.align();
  Offsets o{static_cast<int>(out.nodes.size()), static_cast<int>(out.meshes.size()),
            static_cast<int>(out.accessors.size()), static_cast<int>(out.bufferViews.size()),
            static_cast<int>(out.materials.size()), bin.bytes().size()};
  if (!in.buffers.empty()) bin.bytes().insert(bin.bytes().end(), in.buffers[0].data.begin(), in.buffers[0].data.end());
  for (auto v : in.bufferViews) {
    v.buffer = 0;
    v.byteOffset += o.byte;
    out.bufferViews.push_back(v);
  }
  for (auto a : in.accessors) {
    if (a.bufferView >= 0) a.bufferView += o.view;
    if (a.sparse.isSparse) {
      a.sparse.indices.bufferView += o.view;
      a.sparse.values.bufferView += o.view;
    }
    out.accessors.push_back(a);
  }
  for (auto mat : in.materials) {
    // The scene's colours override the model's defaults by material name.
    auto it = agent.colors.find(mat.name);
    if (it != agent.colors.end())
      mat.pbrMetallicRoughness.baseColorFactor = {it->second[0], it->second[1], it->second[2], 1.0};
    out.materials.push_back(mat);
  }
  for (auto mesh : in.meshes) {
    mesh.name = agent.name + "/" + mesh.name;
    for (auto& p : mesh.primitives) {
      for (auto& [k, v] : p.attributes) v += o.accessor;
      if (p.indices >= 0) p.indices += o.accessor;
      if (p.material >= 0) p.material += o.material;
      for (auto& t : p.targets)
        for (auto& [k, v] : t) v += o.accessor;
    }
    out.meshes.push_back(mesh);
  }
  for (auto n : in.nodes) {
    n.name = agent.name + "/" + n.name;
    for (auto& c : n.children) c += o.node;
    if (n.mesh >= 0) n.mesh += o.mesh;
    out.nodes.push_back(n);
  }
  jointNode.clear();
  for (const auto& j : agent.figure->joints) jointNode.push_back(j.node + o.node);

  tinygltf::Node top;
  top.name = agent.name;
  const Vec3& p = agent.placement.position;
  top.translation = {p.x, p.y, p.z};
  Quat r = glm::angleAxis(glm::radians(agent.placement.yawDegrees), Vec3(0, 1, 0));
  top.rotation = {r.x, r.y, r.z, r.w};
  for (int root : in.scenes.empty() ? std::vector<int>{0} : in.scenes[0].nodes) top.children.push_back(root + o.node);
  out.nodes.push_back(top);
  return static_cast<int>(out.nodes.size()) - 1;
}

void addTracks(tinygltf::Model& out, tinygltf::Animation& anim, const AgentTrack& agent,
               const std::vector<int>& jointNode, int timeAccessor) {
  figure::GltfBuffer bin(out);
  const auto& fig = *agent.figure;
  const size_t frames = agent.frames.size();
  for (size_t j = 0; j < fig.joints.size(); ++j) {
    std::vector<float> q;
    q.reserve(frames * 4);
    Quat prev(1, 0, 0, 0);
    for (size_t f = 0; f < frames; ++f) {
      Quat r = glm::normalize(fig.joints[j].restRotation * agent.frames[f].pose.rotations[j]);
      if (glm::dot(r, prev) < 0) r = -r;  // the short way between keys for linear interpolation
      prev = r;
      for (double c : {r.x, r.y, r.z, r.w}) q.push_back(static_cast<float>(c));
    }
    addLinearChannel(anim, jointNode[j], "rotation", timeAccessor, floats(bin, q, TINYGLTF_TYPE_VEC4, frames));
    if (fig.joints[j].parent < 0) {
      std::vector<float> t;
      for (size_t f = 0; f < frames; ++f) {
        const Vec3& v = agent.frames[f].pose.rootTranslation;
        for (double c : {v.x, v.y, v.z}) t.push_back(static_cast<float>(c));
      }
      addLinearChannel(anim, jointNode[j], "translation", timeAccessor, floats(bin, t, TINYGLTF_TYPE_VEC3, frames));
    }
  }
  // One weights channel per node whose mesh has the face's targets.
  for (int j : fig.morphJoints()) {
    std::vector<float> w;
    w.reserve(frames * fig.targetNames.size());
    for (size_t f = 0; f < frames; ++f)
      for (const auto& name : fig.targetNames) {
        auto it = agent.frames[f].weights.find(name);
        w.push_back(static_cast<float>(it == agent.frames[f].weights.end() ? 0.0 : it->second));
      }
    addLinearChannel(anim, jointNode[static_cast<size_t>(j)], "weights", timeAccessor,
               floats(bin, w, TINYGLTF_TYPE_SCALAR, frames * fig.targetNames.size()));
  }
}

}  // namespace

std::string animationHash(std::string bytes) {
  const std::string key = std::string("\"hash\":\"");
  size_t at = bytes.find(key);
  if (at != std::string::npos) std::memset(bytes.data() + at + key.size(), '0', 16);
  return fmt::format("{:016x}", hashName(bytes));
}

std::string buildAnimationGlb(const std::vector<AgentTrack>& agents, const AnimationInfo& info) {
  tinygltf::Model out;
  out.asset.version = "2.0";
  out.asset.generator = "animconv animate";
  tinygltf::Value::Object extras;
  extras["fps"] = tinygltf::Value(info.fps);
  extras["frameCount"] = tinygltf::Value(static_cast<int>(info.frameCount));
  extras["duration"] = tinygltf::Value(info.duration);
  extras["scene"] = tinygltf::Value(info.scene);
  extras["hash"] = tinygltf::Value(std::string(kHashPlaceholder));
  out.asset.extras = tinygltf::Value(extras);

  tinygltf::Scene scene;
  scene.name = info.scene;
  std::vector<std::vector<int>> jointNodes(agents.size());
  for (size_t a = 0; a < agents.size(); ++a) {
    if (static_cast<int64_t>(agents[a].frames.size()) != info.frameCount)
      throw Error("animate: agent " + agents[a].name + " has " + std::to_string(agents[a].frames.size()) +
                  " frames, expected " + std::to_string(info.frameCount));
    scene.nodes.push_back(addFigure(out, agents[a], jointNodes[a]));
  }
  out.scenes.push_back(scene);
  out.defaultScene = 0;

  if (info.frameCount > 0) {
    figure::GltfBuffer bin(out);
    std::vector<float> times;
    for (int64_t i = 0; i < info.frameCount; ++i) times.push_back(static_cast<float>(frameTime(i, info.fps)));
    int input = bin.boundedFloats(times, TINYGLTF_TYPE_SCALAR, 1);
    tinygltf::Animation anim;
    anim.name = "conversation";
    for (size_t a = 0; a < agents.size(); ++a) addTracks(out, anim, agents[a], jointNodes[a], input);
    out.animations.push_back(anim);
  }

  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&out, stream, false, true)) throw Error("animate: cannot serialise animation.glb");
  std::string bytes = stream.str();
  const std::string key = std::string("\"hash\":\"") + kHashPlaceholder;
  size_t at = bytes.find(key);
  if (at == std::string::npos) throw Error("animate: asset.extras.hash missing from the written glTF");
  std::string hash = animationHash(bytes);
  std::memcpy(bytes.data() + at + 8, hash.data(), 16);
  return bytes;
}

}  // namespace animconv::motion
