#include "render/animation_clip.h"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"
#include "figure/mesh.h"
#include "render/gltf_accessor.h"
#include "render/shading.h"

namespace animconv::render {

namespace {

// Bounds no clip comes near (a million frames: nine hours at 30 fps), so a damaged file is
// refused before its frames are allocated.
constexpr double kMaxFps = 1000;
constexpr double kMaxFrames = 1e6;

std::string partName(const std::string& materialName) {
  auto slash = materialName.rfind('/');
  return slash == std::string::npos ? materialName : materialName.substr(slash + 1);
}

std::vector<glm::vec3> toVec3(const std::vector<float>& f) {
  std::vector<glm::vec3> v(f.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return v;
}

Material materialOf(const tinygltf::Model& model, int index) {
  if (index < 0 || index >= static_cast<int>(model.materials.size()))
    return materialForPart("default", glm::vec3(0.6f));
  const auto& m = model.materials[static_cast<size_t>(index)];
  const auto& c = m.pbrMetallicRoughness.baseColorFactor;
  glm::vec3 color(0.6f);
  if (c.size() >= 3) color = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
  return materialForPart(partName(m.name), color);
}

Mesh readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::string& what) {
  Mesh mesh;
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) throw InputError(what + ": a primitive has no POSITION");
  mesh.positions = toVec3(readFloatAccessor(model, pos->second, 3, what + " POSITION"));
  if (prim.indices >= 0) {
    mesh.indices = readIndexAccessor(model, prim.indices, what + " indices");
  } else {
    mesh.indices.resize(mesh.positions.size() - mesh.positions.size() % 3);
    for (size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<uint32_t>(i);
  }
  mesh.indices.resize(mesh.indices.size() - mesh.indices.size() % 3);
  for (uint32_t i : mesh.indices)
    if (i >= mesh.positions.size()) throw InputError(what + ": an index is past the last vertex");
  auto nrm = prim.attributes.find("NORMAL");
  if (nrm != prim.attributes.end())
    mesh.normals = toVec3(readFloatAccessor(model, nrm->second, 3, what + " NORMAL"));
  if (mesh.normals.size() != mesh.positions.size()) mesh.normals = figure::smoothNormals(mesh.positions, mesh.indices);
  for (auto& n : mesh.normals) {
    const float len = glm::length(n);
    n = len > 0 ? n / len : glm::vec3(0, 1, 0);
  }
  for (size_t t = 0; t < prim.targets.size(); ++t) {
    MorphTarget target;
    const std::string tw = what + " target " + std::to_string(t);
    if (auto p = prim.targets[t].find("POSITION"); p != prim.targets[t].end())
      target.positionDeltas = toVec3(readFloatAccessor(model, p->second, 3, tw + " POSITION"));
    if (auto n = prim.targets[t].find("NORMAL"); n != prim.targets[t].end())
      target.normalDeltas = toVec3(readFloatAccessor(model, n->second, 3, tw + " NORMAL"));
    if ((!target.positionDeltas.empty() && target.positionDeltas.size() != mesh.positions.size()) ||
        (!target.normalDeltas.empty() && target.normalDeltas.size() != mesh.positions.size()))
      throw InputError(tw + ": expected one delta per vertex");
    mesh.targets.push_back(std::move(target));
  }
  mesh.material = materialOf(model, prim.material);
  return mesh;
}

// Resamples a sampler at t = i / fps for every frame i (glTF 2.0 §3.11 interpolation).
std::vector<float> resample(const std::vector<float>& times, const std::vector<float>& values,
                            size_t width, const std::string& interpolation, bool quaternion,
                            int64_t frames, double fps) {
  const bool cubic = interpolation == "CUBICSPLINE";
  const size_t keys = times.size();
  auto key = [&](size_t k) { return &values[(cubic ? 3 * k + 1 : k) * width]; };
  std::vector<float> out(static_cast<size_t>(frames) * width);
  for (int64_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / fps;
    float* dst = &out[static_cast<size_t>(f) * width];
    auto hi = std::upper_bound(times.begin(), times.end(), static_cast<float>(t) + 1e-6f);
    size_t k1 = static_cast<size_t>(hi - times.begin());
    if (k1 == 0 || k1 >= keys || interpolation == "STEP") {
      const size_t k = k1 == 0 ? 0 : k1 - 1;
      std::copy(key(k), key(k) + width, dst);
      continue;
    }
    const size_t k0 = k1 - 1;
    const double span = times[k1] - times[k0];
    const float a = span > 0 ? static_cast<float>(std::clamp((t - times[k0]) / span, 0.0, 1.0)) : 0.0f;
    if (quaternion) {
      glm::quat q0(key(k0)[3], key(k0)[0], key(k0)[1], key(k0)[2]);
      glm::quat q1(key(k1)[3], key(k1)[0], key(k1)[1], key(k1)[2]);
      glm::quat q = glm::normalize(glm::slerp(q0, q1, a));
      dst[0] = q.x, dst[1] = q.y, dst[2] = q.z, dst[3] = q.w;
    } else {
      for (size_t c = 0; c < width; ++c) dst[c] = key(k0)[c] + a * (key(k1)[c] - key(k0)[c]);
    }
  }
  return out;
}

void readAnimation(const tinygltf::Model& model, AnimationClip& clip, const std::string& src) {
  if (model.animations.empty()) return;
  const tinygltf::Animation* anim = &model.animations[0];
  for (const auto& a : model.animations)
    if (a.name == "conversation") anim = &a;
  for (size_t c = 0; c < anim->channels.size(); ++c) {
    const auto& ch = anim->channels[c];
    const std::string channel = src + ": animation '" + anim->name + "' channel " + std::to_string(c);
    if (ch.target_node < 0 || ch.target_node >= static_cast<int>(clip.nodes.size()))
      throw InputError(channel + ": target node " + std::to_string(ch.target_node) + " does not exist (the file has " +
                       std::to_string(clip.nodes.size()) + " nodes)");
    if (ch.sampler < 0 || ch.sampler >= static_cast<int>(anim->samplers.size()))
      throw InputError(channel + ": sampler " + std::to_string(ch.sampler) + " does not exist");
    const auto& s = anim->samplers[static_cast<size_t>(ch.sampler)];
    if (s.interpolation != "LINEAR" && s.interpolation != "STEP" && s.interpolation != "CUBICSPLINE")
      throw InputError(channel + ": interpolation '" + s.interpolation + "'; expected LINEAR, STEP or CUBICSPLINE");
    FrameChannel fc;
    fc.node = ch.target_node;
    const ClipNode& node = clip.nodes[static_cast<size_t>(fc.node)];
    const std::string what = channel + " (" + ch.target_path + " of node " + std::to_string(fc.node) + " '" + node.name + "')";
    if (ch.target_path == "translation") fc.path = FrameChannel::Path::Translation, fc.width = 3;
    else if (ch.target_path == "rotation") fc.path = FrameChannel::Path::Rotation, fc.width = 4;
    else if (ch.target_path == "scale") fc.path = FrameChannel::Path::Scale, fc.width = 3;
    else if (ch.target_path == "weights") {
      fc.path = FrameChannel::Path::Weights;
      fc.width = node.mesh >= 0 ? clip.meshes[static_cast<size_t>(node.mesh)].targetCount : 0;
      if (fc.width == 0) throw InputError(what + ": the node has no morph targets to weigh");
    } else {
      throw InputError(what + ": expected a path of translation, rotation, scale or weights");
    }
    const auto times = readFloatAccessor(model, s.input, 1, what + " input");
    for (size_t k = 0; k < times.size(); ++k)
      if (!std::isfinite(times[k]) || (k > 0 && times[k] < times[k - 1]))
        throw InputError(what + " input: key time " + std::to_string(k) + " is not a finite time at or after the one before");
    const auto values = fc.path == FrameChannel::Path::Weights
                            ? readFloatAccessor(model, s.output, 1, what + " output")
                            : readFloatAccessor(model, s.output, static_cast<int>(fc.width), what + " output");
    const size_t perKey = fc.width * (s.interpolation == "CUBICSPLINE" ? 3 : 1);
    if (times.empty() || values.size() != times.size() * perKey)
      throw InputError(what + ": expected " + std::to_string(perKey) + " values per key time");
    for (float v : values)
      if (!std::isfinite(v)) throw InputError(what + " output: a value that is not a finite number");
    fc.perFrame = resample(times, values, fc.width, s.interpolation,
                           fc.path == FrameChannel::Path::Rotation, clip.frameCount, clip.fps);
    clip.channels.push_back(std::move(fc));
  }
}

double extraNumber(const tinygltf::Value& extras, const char* key, double fallback) {
  if (!extras.IsObject() || !extras.Has(key)) return fallback;
  const auto& v = extras.Get(key);
  return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

std::string extraString(const tinygltf::Value& extras, const char* key) {
  if (!extras.IsObject() || !extras.Has(key) || !extras.Get(key).IsString()) return {};
  return extras.Get(key).Get<std::string>();
}

}  // namespace

AnimationClip AnimationClip::fromModel(const tinygltf::Model& model, const std::string& src,
                                       const std::string& fallbackHash) {
  AnimationClip clip;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& gm = model.meshes[m];
    ClipMesh cm;
    cm.name = gm.name;
    for (double w : gm.weights) cm.weights.push_back(static_cast<float>(w));
    for (const auto& prim : gm.primitives) {
      if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) continue;
      cm.primitives.push_back(readPrimitive(model, prim, src + ": mesh '" + gm.name + "'"));
      cm.targetCount = std::max(cm.targetCount, cm.primitives.back().targets.size());
    }
    cm.weights.resize(cm.targetCount, 0.0f);
    clip.meshes.push_back(std::move(cm));
  }
  clip.nodes.resize(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const auto& gn = model.nodes[i];
    ClipNode& n = clip.nodes[i];
    n.name = gn.name;
    if (gn.mesh < -1 || gn.mesh >= static_cast<int>(clip.meshes.size()))
      throw InputError(src + ": node " + std::to_string(i) + " '" + gn.name + "' names mesh " + std::to_string(gn.mesh) +
                       ", which does not exist (the file has " + std::to_string(clip.meshes.size()) + ")");
    n.mesh = gn.mesh;
    if (gn.translation.size() == 3) n.translation = {gn.translation[0], gn.translation[1], gn.translation[2]};
    if (gn.rotation.size() == 4)
      n.rotation = glm::normalize(glm::quat(static_cast<float>(gn.rotation[3]), static_cast<float>(gn.rotation[0]),
                                            static_cast<float>(gn.rotation[1]), static_cast<float>(gn.rotation[2])));
    if (gn.scale.size() == 3) n.scale = {gn.scale[0], gn.scale[1], gn.scale[2]};
    if (gn.matrix.size() == 16) {
      n.hasMatrix = true;
      for (int k = 0; k < 16; ++k) n.matrix[k / 4][k % 4] = static_cast<float>(gn.matrix[static_cast<size_t>(k)]);
    }
    for (double w : gn.weights) n.weights.push_back(static_cast<float>(w));
    if (n.mesh >= 0 && n.weights.empty()) n.weights = clip.meshes[static_cast<size_t>(n.mesh)].weights;
    if (n.mesh >= 0) n.weights.resize(clip.meshes[static_cast<size_t>(n.mesh)].targetCount, 0.0f);
    for (int c : gn.children) {
      if (c < 0 || c >= static_cast<int>(model.nodes.size()) || clip.nodes[static_cast<size_t>(c)].parent >= 0)
        throw InputError(src + ": node " + std::to_string(i) + " '" + gn.name + "': child " + std::to_string(c) +
                         " does not exist or has another parent");
      clip.nodes[static_cast<size_t>(c)].parent = static_cast<int>(i);
    }
  }
  // Parents before children: a walk from every root (a cycle leaves nodes unvisited).
  std::function<void(int)> visit = [&](int i) {
    clip.order.push_back(i);
    for (int c : model.nodes[static_cast<size_t>(i)].children) visit(c);
  };
  for (size_t i = 0; i < clip.nodes.size(); ++i)
    if (clip.nodes[i].parent < 0) visit(static_cast<int>(i));
  if (clip.order.size() != clip.nodes.size()) throw InputError(src + ": the node hierarchy has a cycle");

  const auto& extras = model.asset.extras;
  clip.fps = extraNumber(extras, "fps", 30.0);
  if (!(clip.fps > 0 && clip.fps <= kMaxFps)) throw InputError(src + ": asset.extras.fps: expected a number above 0 up to 1000");
  double lastKey = 0;
  for (const auto& a : model.animations)
    for (const auto& s : a.samplers)
      if (s.input >= 0 && s.input < static_cast<int>(model.accessors.size()) &&
          !model.accessors[static_cast<size_t>(s.input)].maxValues.empty())
        lastKey = std::max(lastKey, model.accessors[static_cast<size_t>(s.input)].maxValues[0]);
  const double frameCount = extraNumber(extras, "frameCount", std::floor(lastKey * clip.fps + 1e-6) + 1);
  if (!(frameCount >= 1 && frameCount <= kMaxFrames) || frameCount != std::floor(frameCount))
    throw InputError(src + ": asset.extras.frameCount: expected a whole number from 1 to " +
                     std::to_string(static_cast<int64_t>(kMaxFrames)));
  clip.frameCount = static_cast<int64_t>(frameCount);
  clip.sceneName = extraString(extras, "scene");
  clip.hash = extraString(extras, "hash");
  if (clip.hash.empty()) clip.hash = fallbackHash;
  readAnimation(model, clip, src);
  return clip;
}

AnimationClip AnimationClip::load(const std::filesystem::path& glb) {
  if (!std::filesystem::exists(glb))
    throw InputError(glb.string() + ": no such file (run `animconv animate` first)");
  return fromBytes(readFile(glb), glb.string());
}

std::string AnimationClip::hashOf(const std::filesystem::path& glb) {
  // A glTF binary: a 12-byte header, then the JSON chunk (its length, "JSON", the text); only
  // those are read, not the clip's buffers.
  std::ifstream in(glb, std::ios::binary);
  char head[20];
  if (in.read(head, sizeof head) && std::memcmp(head, "glTF", 4) == 0 && std::memcmp(head + 16, "JSON", 4) == 0) {
    uint32_t length = 0;
    std::memcpy(&length, head + 12, sizeof length);
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(glb, ec);
    std::string text(!ec && length <= size - sizeof head ? length : 0, '\0');
    if (!text.empty() && in.read(text.data(), static_cast<std::streamsize>(length))) {
      const auto json = nlohmann::json::parse(text, nullptr, false);
      const auto hash = nlohmann::json::json_pointer("/asset/extras/hash");
      if (!json.is_discarded() && json.contains(hash) && json.at(hash).is_string() &&
          !json.at(hash).get_ref<const std::string&>().empty())
        return json.at(hash).get<std::string>();
    }
  }
  return load(glb).hash;
}

AnimationClip AnimationClip::fromBytes(const std::string& bytes, const std::string& sourceName) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned>(bytes.size())))
    throw InputError(sourceName + ": not a readable glTF binary: " + err);
  // Without asset.extras.hash the file's own bytes identify the animation.
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hashName(bytes)));
  return fromModel(model, sourceName, hex);
}

FramePose AnimationClip::pose(int64_t frame) const {
  frame = std::clamp<int64_t>(frame, 0, frameCount - 1);
  const size_t n = nodes.size();
  std::vector<glm::vec3> t(n), s(n);
  std::vector<glm::quat> r(n);
  FramePose pose;
  pose.world.resize(n);
  pose.weights.resize(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = nodes[i].translation, r[i] = nodes[i].rotation, s[i] = nodes[i].scale;
    pose.weights[i] = nodes[i].weights;
  }
  for (const auto& ch : channels) {
    const float* v = &ch.perFrame[static_cast<size_t>(frame) * ch.width];
    const auto i = static_cast<size_t>(ch.node);
    switch (ch.path) {
      case FrameChannel::Path::Translation: t[i] = {v[0], v[1], v[2]}; break;
      case FrameChannel::Path::Rotation: r[i] = glm::normalize(glm::quat(v[3], v[0], v[1], v[2])); break;
      case FrameChannel::Path::Scale: s[i] = {v[0], v[1], v[2]}; break;
      case FrameChannel::Path::Weights: pose.weights[i].assign(v, v + ch.width); break;
    }
  }
  for (int idx : order) {
    const auto i = static_cast<size_t>(idx);
    const ClipNode& node = nodes[i];
    glm::mat4 local = node.hasMatrix ? node.matrix
                                     : glm::translate(glm::mat4(1.0f), t[i]) * glm::mat4_cast(r[i]) *
                                           glm::scale(glm::mat4(1.0f), s[i]);
    pose.world[i] = node.parent >= 0 ? pose.world[static_cast<size_t>(node.parent)] * local : local;
  }
  return pose;
}

}  // namespace animconv::render
