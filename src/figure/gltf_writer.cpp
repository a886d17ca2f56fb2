#include "figure/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <tiny_gltf.h>

#include "figure/gltf_buffer.h"

namespace animconv::figure {
namespace {

tinygltf::Value toValue(const nlohmann::json& j) {
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (const auto& [k, v] : j.items()) o[k] = toValue(v);
    return tinygltf::Value(std::move(o));
  }
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& v : j) a.push_back(toValue(v));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  return {};
}

// Rounds to 1e-4 so extras read as the numbers they mean.
double tidy(double v) { return double(std::llround(v * 1e4)) / 1e4; }

class GltfBuilder {
 public:
  tinygltf::Model model;
  GltfBuffer buffer{model};

  int vec3Accessor(const std::vector<glm::vec3>& v, bool withBounds) {
    const size_t size = v.size() * sizeof(glm::vec3);
    if (!withBounds)
      return buffer.accessor(v.data(), size, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(),
                             TINYGLTF_TARGET_ARRAY_BUFFER);
    std::vector<float> flat(3 * v.size());
    if (size) std::memcpy(flat.data(), v.data(), size);
    return buffer.boundedFloats(flat, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  int zeroAccessor(size_t count) {
    auto [it, fresh] = zeros_.try_emplace(count, -1);
    if (fresh) it->second = vec3Accessor(std::vector<glm::vec3>(count, glm::vec3(0.0f)), true);
    return it->second;
  }

  // Two-byte indices where the vertices allow.
  int indexAccessor(const std::vector<uint32_t>& idx, size_t vertexCount) {
    if (vertexCount < 65535) {
      std::vector<uint16_t> small(idx.begin(), idx.end());
      return buffer.accessor(small.data(), small.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                             TINYGLTF_TYPE_SCALAR, idx.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    return buffer.accessor(idx.data(), idx.size() * 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                           idx.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }

  int material(const std::string& name, const glm::vec3& color, double roughness) {
    for (size_t i = 0; i < model.materials.size(); ++i)
      if (model.materials[i].name == name) return int(i);
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {color.r, color.g, color.b, 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = roughness;
    model.materials.push_back(m);
    return int(model.materials.size()) - 1;
  }

 private:
  std::map<size_t, int> zeros_;
};

// Glossy eyes and teeth catch a specular highlight; cloth and skin are matte.
double roughnessOf(const std::string& material) {
  if (material == "eye-white" || material == "iris" || material == "pupil") return 0.12;
  if (material == "teeth" || material == "lips") return 0.35;
  if (material == "skin") return 0.55;
  if (material == "shoes") return 0.4;
  return 0.8;
}

tinygltf::Value limitsValue(const RangeOfMotion& l) {
  auto pair = [](const std::array<double, 2>& r) {
    return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(tidy(r[0])), tinygltf::Value(tidy(r[1]))});
  };
  return tinygltf::Value(tinygltf::Value::Object{{"x", pair(l.x)}, {"y", pair(l.y)}, {"z", pair(l.z)}});
}

tinygltf::Value vec3Value(const glm::vec3& v) {
  return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(tidy(v.x)), tinygltf::Value(tidy(v.y)),
                                                tinygltf::Value(tidy(v.z))});
}

int addSegmentMesh(GltfBuilder& b, const FigureAsset& asset, const Segment& seg, const glm::vec3& origin) {
  tinygltf::Mesh mesh;
  mesh.name = seg.joint;
  for (const MeshPart& part : seg.parts) {
    std::vector<glm::vec3> local(part.positions.size());
    for (size_t i = 0; i < local.size(); ++i) local[i] = part.positions[i] - origin;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = b.vec3Accessor(local, true);
    prim.attributes["NORMAL"] = b.vec3Accessor(part.normals, false);
    prim.indices = b.indexAccessor(part.indices, local.size());
    const auto color = asset.params.colors.find(part.material);
    prim.material = b.material(part.material,
                               color != asset.params.colors.end() ? color->second : glm::vec3(0.7f), roughnessOf(part.material));
    if (seg.morph) {
      if (part.targetOffsets.size() != asset.targetNames.size())
        throw std::logic_error("figure: segment " + seg.joint + " lacks morph targets");
      // POSITION offsets only: the displacements are small and smooth, so the rest normals
      // shade the moved surface well, and the file stays half the size.
      for (const auto& offsets : part.targetOffsets) {
        const bool still =
            std::all_of(offsets.begin(), offsets.end(), [](const glm::vec3& d) { return d == glm::vec3(0.0f); });
        prim.targets.push_back({{"POSITION", still ? b.zeroAccessor(offsets.size()) : b.vec3Accessor(offsets, true)}});
      }
    }
    mesh.primitives.push_back(prim);
  }
  if (seg.morph) {
    tinygltf::Value::Array names;
    for (const auto& n : asset.targetNames) names.emplace_back(n);
    mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    mesh.weights.assign(asset.targetNames.size(), 0.0);
  }
  b.model.meshes.push_back(mesh);
  return int(b.model.meshes.size()) - 1;
}

}  // namespace

std::string writeFigureGlb(const FigureAsset& asset) {
  GltfBuilder b;
  tinygltf::Model& m = b.model;
  m.asset.version = "2.0";
  m.asset.generator = "animconv-make-models";
  for (size_t i = 0; i < asset.joints.size(); ++i) {
    const JointSpec& j = asset.joints[i];
    tinygltf::Node node;
    node.name = j.name;
    const glm::vec3 t = j.parent < 0 ? j.position : j.position - asset.joints[size_t(j.parent)].position;
    node.translation = {t.x, t.y, t.z};
    tinygltf::Value::Object extras{{"limits", limitsValue(j.limits)},
                                   {"end", vec3Value(j.end - j.position)},
                                   {"segmentLength", tinygltf::Value(tidy(glm::length(j.end - j.position)))}};
    if (auto more = asset.jointExtras.find(j.name); more != asset.jointExtras.end())
      for (const auto& [k, v] : more->second.items()) extras[k] = toValue(v);
    if (j.parent < 0) {
      const BodyLandmarks& body = asset.body;
      extras["model"] = tinygltf::Value(asset.params.name);
      extras["height"] = tinygltf::Value(tidy(body.height));
      extras["armLength"] = tinygltf::Value(tidy(body.upperArm + body.forearm + body.handLength));
      extras["shoulderWidth"] = tinygltf::Value(tidy(2.0 * body.shoulderX));
      extras["eyeHeight"] = tinygltf::Value(tidy(body.eyeY));
    }
    node.extras = tinygltf::Value(std::move(extras));
    m.nodes.push_back(node);
  }
  for (size_t i = 0; i < asset.joints.size(); ++i)
    if (asset.joints[i].parent >= 0) m.nodes[size_t(asset.joints[i].parent)].children.push_back(int(i));
  for (const Segment& seg : asset.segments) {
    size_t index = 0;
    while (index < asset.joints.size() && asset.joints[index].name != seg.joint) ++index;
    if (index == asset.joints.size()) throw std::logic_error("figure: segment on unknown joint " + seg.joint);
    if (m.nodes[index].mesh >= 0) throw std::logic_error("figure: two segments on joint " + seg.joint);
    m.nodes[index].mesh = addSegmentMesh(b, asset, seg, asset.joints[index].position);
  }
  tinygltf::Scene scene;
  scene.name = asset.params.name;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw std::runtime_error("figure: tinygltf could not write the model");
  return out.str();
}

}  // namespace animconv::figure
