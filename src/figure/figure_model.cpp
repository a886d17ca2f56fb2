#include "figure/figure_model.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"

namespace animconv::figure {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& path, const std::string& what) {
  throw Error(FileLoc{file.string(), 0, 0}, path, what);
}

double number(const std::filesystem::path& file, const tinygltf::Value& v, const std::string& path) {
  if (!v.IsNumber()) fail(file, path, "expected a number");
  return v.GetNumberAsDouble();
}

const tinygltf::Value& member(const std::filesystem::path& file, const tinygltf::Value& obj, const std::string& key,
                              const std::string& path) {
  if (!obj.IsObject() || !obj.Has(key)) fail(file, path + "." + key, "missing");
  return obj.Get(key);
}

std::array<double, 2> range(const std::filesystem::path& file, const tinygltf::Value& v, const std::string& path) {
  if (!v.IsArray() || v.ArrayLen() != 2) fail(file, path, "expected [min, max] in degrees");
  std::array<double, 2> r{number(file, v.Get(0), path + "[0]"), number(file, v.Get(1), path + "[1]")};
  if (r[0] > r[1]) fail(file, path, "expected min <= max");
  return r;
}

glm::dvec3 vec3(const std::filesystem::path& file, const tinygltf::Value& v, const std::string& path) {
  if (!v.IsArray() || v.ArrayLen() != 3) fail(file, path, "expected [x, y, z]");
  return {number(file, v.Get(0), path + "[0]"), number(file, v.Get(1), path + "[1]"), number(file, v.Get(2), path + "[2]")};
}

}  // namespace

const std::vector<std::string>& requiredJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"humanoid_root", "sacroiliac", "vl5", "vt10", "vt1", "vc4", "skullbase", "temporomandibular"};
    for (const std::string s : {"l_", "r_"}) {
      for (const char* j : {"hip", "knee", "talocrural", "sternoclavicular", "shoulder", "elbow", "radiocarpal",
                            "eyeball_joint", "eyelid_joint", "eyebrow_joint", "carpometacarpal_1", "metacarpophalangeal_1",
                            "carpal_interphalangeal_1"})
        n.push_back(s + j);
      for (int f = 2; f <= 5; ++f)
        for (const char* j : {"carpometacarpal_", "metacarpophalangeal_", "carpal_proximal_interphalangeal_",
                              "carpal_distal_interphalangeal_"})
          n.push_back(s + j + std::to_string(f));
    }
    return n;
  }();
  return names;
}

const ModelJoint& FigureModel::joint(const std::string& name) const {
  const auto it = jointIndex.find(name);
  if (it == jointIndex.end()) throw Error(file.string() + ": figure " + model + " has no joint '" + name + "'");
  return joints[size_t(it->second)];
}

std::optional<int> FigureModel::find(const std::string& name) const {
  const auto it = jointIndex.find(name);
  if (it == jointIndex.end()) return std::nullopt;
  return it->second;
}

Skeleton FigureModel::skeleton() const {
  return Skeleton(std::vector<Joint>(joints.begin(), joints.end()), measures);
}

std::vector<int> FigureModel::morphJoints() const {
  std::vector<int> out;
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].hasMorphTargets) out.push_back(int(i));
  return out;
}

FigureModel loadFigureModel(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": figure model not found");
  return parseFigureModel(readFile(path), path);
}

FigureModel parseFigureModel(const std::string& bytes, const std::filesystem::path& path) {
  FigureModel fig;
  fig.file = path;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&fig.gltf, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   unsigned(bytes.size())))
    fail(path, "", "not a readable glTF binary: " + (err.empty() ? std::string("unknown error") : err));
  const tinygltf::Model& g = fig.gltf;
  if (g.scenes.empty() || g.scenes[0].nodes.size() != 1) fail(path, "scenes[0].nodes", "expected one root node");
  const int rootNode = g.scenes[0].nodes[0];
  if (rootNode < 0 || size_t(rootNode) >= g.nodes.size() || g.nodes[size_t(rootNode)].name != "humanoid_root")
    fail(path, "scenes[0].nodes[0]", "expected the node humanoid_root");

  // Depth-first from the root, so a parent always precedes its children.
  std::vector<std::pair<int, int>> stack{{rootNode, -1}};
  while (!stack.empty()) {
    const auto [n, parent] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = g.nodes[size_t(n)];
    const std::string where = "nodes[" + std::to_string(n) + "]";
    ModelJoint j;
    j.name = node.name;
    j.parent = parent;
    j.node = n;
    if (node.name.empty()) fail(path, where + ".name", "expected a joint name");
    if (fig.jointIndex.count(node.name)) fail(path, where + ".name", "joint '" + node.name + "' appears twice");
    if (!node.matrix.empty()) fail(path, where + ".matrix", "expected translation/rotation, not a matrix");
    if (node.translation.size() == 3) j.restTranslation = {node.translation[0], node.translation[1], node.translation[2]};
    if (node.rotation.size() == 4) j.restRotation = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const tinygltf::Value& limits = member(path, node.extras, "limits", where + ".extras");
    j.limits = RangeOfMotion{range(path, member(path, limits, "x", where + ".extras.limits"), where + ".extras.limits.x"),
                             range(path, member(path, limits, "y", where + ".extras.limits"), where + ".extras.limits.y"),
                             range(path, member(path, limits, "z", where + ".extras.limits"), where + ".extras.limits.z")};
    j.end = vec3(path, member(path, node.extras, "end", where + ".extras"), where + ".extras.end");
    j.segmentLength = number(path, member(path, node.extras, "segmentLength", where + ".extras"), where + ".extras.segmentLength");
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= g.meshes.size()) fail(path, where + ".mesh", "no such mesh");
      const tinygltf::Mesh& mesh = g.meshes[size_t(node.mesh)];
      if (!mesh.primitives.empty() && !mesh.primitives[0].targets.empty()) {
        j.hasMorphTargets = true;
        const std::string mwhere = "meshes[" + std::to_string(node.mesh) + "].extras.targetNames";
        const tinygltf::Value& names = member(path, mesh.extras, "targetNames", "meshes[" + std::to_string(node.mesh) + "].extras");
        std::vector<std::string> list;
        for (size_t i = 0; names.IsArray() && i < names.ArrayLen(); ++i) list.push_back(names.Get(int(i)).Get<std::string>());
        if (list.size() != mesh.primitives[0].targets.size()) fail(path, mwhere, "expected one name per morph target");
        if (fig.targetNames.empty()) fig.targetNames = list;
        else if (fig.targetNames != list) fail(path, mwhere, "expected the same targets as the other morph meshes");
      }
    }
    fig.jointIndex[j.name] = int(fig.joints.size());
    const int self = int(fig.joints.size());
    if (parent >= 0) fig.joints[size_t(parent)].children.push_back(self);
    fig.joints.push_back(std::move(j));
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
      if (*it < 0 || size_t(*it) >= g.nodes.size()) fail(path, where + ".children", "no such node");
      stack.push_back({*it, self});
    }
  }
  for (const std::string& name : requiredJointNames())
    if (!fig.jointIndex.count(name)) fail(path, "nodes", "missing the H-Anim joint '" + name + "'");
  if (fig.targetNames.empty()) fail(path, "meshes", "expected a face mesh with morph targets");

  const tinygltf::Value& rootExtras = g.nodes[size_t(rootNode)].extras;
  const std::string rw = "nodes[" + std::to_string(rootNode) + "].extras";
  fig.model = rootExtras.Has("model") && rootExtras.Get("model").IsString() ? rootExtras.Get("model").Get<std::string>()
                                                                            : path.stem().string();
  Measures& m = fig.measures;
  // Metres, within what a standing adult figure measures (placement and gaze rely on them).
  auto metres = [&](const char* key, double lo, double hi) {
    const double v = number(path, member(path, rootExtras, key, rw), rw + "." + key);
    if (!(v >= lo && v <= hi)) fail(path, rw + "." + key, "expected " + std::to_string(lo) + " to " + std::to_string(hi) + " m");
    return v;
  };
  m.height = metres("height", 0.5, 3.0);
  m.armLength = metres("armLength", 0.1, 1.5);
  m.shoulderWidth = metres("shoulderWidth", 0.1, 1.0);
  m.eyeHeight = metres("eyeHeight", 0.3, 3.0);
  const ModelJoint& jaw = fig.joint("temporomandibular");
  const tinygltf::Value& jx = g.nodes[size_t(jaw.node)].extras;
  if (jx.Has("jawOpeningDegrees")) {
    const tinygltf::Value& o = jx.Get("jawOpeningDegrees");
    for (const std::string& key : o.Keys())
      fig.jawOpeningDegrees[key] = number(path, o.Get(key), "nodes[" + std::to_string(jaw.node) + "].extras.jawOpeningDegrees." + key);
  }
  return fig;
}

}  // namespace animconv::figure
