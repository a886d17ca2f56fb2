#include "animation_reading.h"

#include <cstring>
#include <stdexcept>

namespace animconv::motion::test {

namespace {

std::vector<float> floatsOf(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<size_t>(accessor));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("expected a float accessor");
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<size_t>(a.bufferView));
  const size_t n = a.count * static_cast<size_t>(components);
  const size_t stride = v.byteStride ? v.byteStride : components * sizeof(float);
  const unsigned char* p = m.buffers.at(static_cast<size_t>(v.buffer)).data.data() + v.byteOffset + a.byteOffset;
  std::vector<float> out(n);
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i * components], p + i * stride, components * sizeof(float));
  return out;
}

}  // namespace

AnimationClip::AnimationClip(const std::filesystem::path& glb) {
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&model_, &err, &warn, glb.string()))
    throw std::runtime_error(glb.string() + ": " + err);
  parent_.assign(model_.nodes.size(), -1);
  for (size_t i = 0; i < model_.nodes.size(); ++i) {
    byName_[model_.nodes[i].name] = static_cast<int>(i);
    for (int c : model_.nodes[i].children) parent_.at(static_cast<size_t>(c)) = static_cast<int>(i);
  }
  if (model_.asset.extras.Has("fps")) fps_ = model_.asset.extras.Get("fps").GetNumberAsDouble();
  if (model_.animations.size() != 1) throw std::runtime_error(glb.string() + ": expected one animation");
  const tinygltf::Animation& anim = model_.animations[0];
  for (const auto& c : anim.channels) {
    const auto& s = anim.samplers.at(static_cast<size_t>(c.sampler));
    frames_ = static_cast<int>(model_.accessors.at(static_cast<size_t>(s.input)).count);
    if (c.target_path == "rotation") {
      auto f = floatsOf(model_, s.output, 4);
      auto& keys = rotations_[c.target_node];
      for (size_t i = 0; i + 3 < f.size(); i += 4) keys.emplace_back(f[i + 3], f[i], f[i + 1], f[i + 2]);  // w, x, y, z
    } else if (c.target_path == "translation") {
      auto f = floatsOf(model_, s.output, 3);
      auto& keys = translations_[c.target_node];
      for (size_t i = 0; i + 2 < f.size(); i += 3) keys.emplace_back(f[i], f[i + 1], f[i + 2]);
    }
  }
}

int AnimationClip::node(const std::string& name) const {
  auto it = byName_.find(name);
  if (it == byName_.end()) throw std::runtime_error("animation.glb has no node " + name);
  return it->second;
}

glm::dquat AnimationClip::rotation(int n, int frame) const {
  auto it = rotations_.find(n);
  if (it != rotations_.end()) return glm::normalize(it->second.at(static_cast<size_t>(frame)));
  const auto& r = model_.nodes.at(static_cast<size_t>(n)).rotation;
  return r.size() == 4 ? glm::dquat(r[3], r[0], r[1], r[2]) : glm::dquat(1, 0, 0, 0);
}

glm::dmat4 AnimationClip::local(int n, int frame) const {
  const tinygltf::Node& node = model_.nodes.at(static_cast<size_t>(n));
  glm::dvec3 t(0.0);
  auto tr = translations_.find(n);
  if (tr != translations_.end()) t = tr->second.at(static_cast<size_t>(frame));
  else if (node.translation.size() == 3) t = glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
  glm::dvec3 s(1.0);
  if (node.scale.size() == 3) s = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
  glm::dmat4 m = glm::mat4_cast(rotation(n, frame));
  m[0] *= s.x, m[1] *= s.y, m[2] *= s.z;
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

glm::dmat4 AnimationClip::world(int n, int frame) const {
  glm::dmat4 m = local(n, frame);
  for (int p = parent_.at(static_cast<size_t>(n)); p >= 0; p = parent_.at(static_cast<size_t>(p))) m = local(p, frame) * m;
  return m;
}

}  // namespace animconv::motion::test
