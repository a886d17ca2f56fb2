#include "synthetic_clip.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "direction/direct.h"
#include "figure/gltf_buffer.h"
#include "figure/gltf_channel.h"
#include "render/set_builder.h"
#include "test_support.h"

namespace animconv::test {

namespace {

using figure::addLinearChannel;

struct Builder {
  tinygltf::Model model;
  figure::GltfBuffer buffer{model};

  Builder() { model.asset.version = "2.0"; }

  // Positions and samplers' inputs carry their bounds.
  int accessor(const std::vector<float>& data, int type, int components, bool minmax = false) {
    if (minmax || type == TINYGLTF_TYPE_VEC3) return buffer.boundedFloats(data, type, components);
    return buffer.accessor(data.data(), data.size() * sizeof(float), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                           data.size() / static_cast<size_t>(components));
  }

  int indices(const std::vector<uint32_t>& idx) {
    return buffer.accessor(idx.data(), idx.size() * sizeof(uint32_t), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                           TINYGLTF_TYPE_SCALAR, idx.size());
  }

  int material(const std::string& name, double r, double g, double b) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {r, g, b, 1.0};
    model.materials.push_back(m);
    return static_cast<int>(model.materials.size() - 1);
  }

  // A mesh of one triangle primitive.
  int mesh(const std::string& name, tinygltf::Primitive prim, const std::vector<uint32_t>& idx, int material) {
    prim.indices = indices(idx);
    prim.material = material;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(std::move(prim));
    model.meshes.push_back(std::move(m));
    return static_cast<int>(model.meshes.size() - 1);
  }

  // A box centred at c with half sizes h (no normals: the renderer computes them).
  int box(const std::string& name, const float c[3], const float h[3], int mat) {
    std::vector<float> p;
    for (int i = 0; i < 8; ++i)
      for (int k = 0; k < 3; ++k) p.push_back(c[k] + ((i >> k) & 1 ? h[k] : -h[k]));
    std::vector<uint32_t> idx = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = accessor(p, TINYGLTF_TYPE_VEC3, 3);
    return mesh(name, prim, idx, mat);
  }

  // A UV sphere with normals and one morph target that opens the lower half ("jaw").
  int head(const std::string& name, float radius, int skin) {
    std::vector<float> p, n, d;
    std::vector<uint32_t> idx;
    const int rings = 16, segs = 24;
    for (int r = 0; r <= rings; ++r)
      for (int s = 0; s <= segs; ++s) {
        const double th = M_PI * r / rings, ph = 2 * M_PI * s / segs;
        const float x = static_cast<float>(std::sin(th) * std::cos(ph)), y = static_cast<float>(std::cos(th)),
                    z = static_cast<float>(std::sin(th) * std::sin(ph));
        p.insert(p.end(), {radius * x, radius * y, radius * z});
        n.insert(n.end(), {x, y, z});
        d.insert(d.end(), {0.0f, y < -0.2f ? -0.04f : 0.0f, 0.0f});
      }
    for (int r = 0; r < rings; ++r)
      for (int s = 0; s < segs; ++s) {
        const uint32_t a = static_cast<uint32_t>(r * (segs + 1) + s), b = a + segs + 1;
        idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = accessor(p, TINYGLTF_TYPE_VEC3, 3);
    prim.attributes["NORMAL"] = accessor(n, TINYGLTF_TYPE_VEC3, 3);
    prim.targets.push_back({{"POSITION", accessor(d, TINYGLTF_TYPE_VEC3, 3)}});
    const int id = mesh(name, prim, idx, skin);
    auto& m = model.meshes.back();
    m.weights = {0.0};
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(std::string("AU26"))});
    m.extras = tinygltf::Value(extras);
    return id;
  }

  int node(const std::string& name, int mesh, std::vector<double> t, int parent) {
    tinygltf::Node nd;
    nd.name = name;
    nd.mesh = mesh;
    nd.translation = std::move(t);
    model.nodes.push_back(nd);
    const int id = static_cast<int>(model.nodes.size() - 1);
    if (parent >= 0) model.nodes[static_cast<size_t>(parent)].children.push_back(id);
    return id;
  }
};

}  // namespace

void writeSyntheticClip(const std::filesystem::path& glb, const SyntheticClipOptions& o) {
  Builder b;
  const int skin = b.material("Gilbert/skin", 0.8, 0.6, 0.48);
  const int shirt = b.material("Gilbert/shirt", 0.2, 0.3, 0.55);
  const int shirt2 = b.material("George/shirt", 0.55, 0.25, 0.2);
  const int iris = b.material("Gilbert/iris", 0.1, 0.08, 0.06);
  const float torsoC[3] = {0, 1.1f, 0}, torsoH[3] = {0.18f, 0.35f, 0.11f};
  const float armC[3] = {0, -0.3f, 0}, armH[3] = {0.045f, 0.3f, 0.045f};
  const float legC[3] = {0, 0.37f, 0}, legH[3] = {0.15f, 0.37f, 0.1f};
  const float eyeC[3] = {0, 0, 0}, eyeH[3] = {0.012f, 0.012f, 0.012f};
  const int torso = b.box("torso", torsoC, torsoH, shirt);
  const int torso2 = b.box("torso2", torsoC, torsoH, shirt2);
  const int arm = b.box("arm", armC, armH, skin);
  const int legs = b.box("legs", legC, legH, shirt);
  const int eye = b.box("eye", eyeC, eyeH, iris);
  tinygltf::Animation anim;
  anim.name = "conversation";
  std::vector<float> times;
  for (int i = 0; i < o.frames; ++i) times.push_back(static_cast<float>(i / o.fps));
  const int input = b.accessor(times, TINYGLTF_TYPE_SCALAR, 1, true);
  int gilbertHead = -1, gilbertArm = -1, georgeRoot = -1;
  for (int agent = 0; agent < 2; ++agent) {
    const std::string name = agent == 0 ? "Gilbert" : "George";
    const double x = agent == 0 ? -0.6 : 0.6;
    const int top = b.node(name, -1, {x, 0, 0}, -1);
    // Facing the other agent: a quarter turn about y.
    const double s = std::sqrt(0.5);
    b.model.nodes[static_cast<size_t>(top)].rotation = {0, agent == 0 ? s : -s, 0, s};
    const int root = b.node(name + "/humanoid_root", agent == 0 ? torso : torso2, {0, 0, 0}, top);
    b.node(name + "/l_hip", legs, {0, 0, 0}, root);
    const int skull = b.node(name + "/skullbase", b.head(name + "/face", 0.12f, skin), {0, 1.6, 0}, root);
    b.node(name + "/l_eyeball_joint", eye, {-0.04, 0.02, 0.11}, skull);
    b.node(name + "/r_eyeball_joint", eye, {0.04, 0.02, 0.11}, skull);
    const int rs = b.node(name + "/r_shoulder", arm, {-0.23, 1.42, 0}, root);
    b.node(name + "/l_shoulder", arm, {0.23, 1.42, 0}, root);
    if (agent == 0) gilbertHead = skull, gilbertArm = rs;
    else georgeRoot = root;
  }
  // Gilbert raises his right arm and opens his jaw; George bobs (a nod of the whole body).
  std::vector<float> rot, weights, trans;
  for (int i = 0; i < o.frames; ++i) {
    const double a = o.armSwingDegrees * M_PI / 180 * i / std::max(1, o.frames - 1);
    rot.insert(rot.end(), {static_cast<float>(-std::sin(a / 2)), 0.0f, 0.0f, static_cast<float>(std::cos(a / 2))});
    weights.push_back(static_cast<float>(i) / static_cast<float>(std::max(1, o.frames - 1)));
    const double step = o.georgeStepMetres * i / std::max(1, o.frames - 1);
    trans.insert(trans.end(), {0.0f, static_cast<float>(-0.02 * std::sin(i * 0.9)), static_cast<float>(step)});
  }
  addLinearChannel(anim, gilbertArm, "rotation", input, b.accessor(rot, TINYGLTF_TYPE_VEC4, 4));
  addLinearChannel(anim, gilbertHead, "weights", input, b.accessor(weights, TINYGLTF_TYPE_SCALAR, 1));
  addLinearChannel(anim, georgeRoot, "translation", input, b.accessor(trans, TINYGLTF_TYPE_VEC3, 3));
  b.model.animations.push_back(anim);
  tinygltf::Scene scene;
  scene.nodes = {0, static_cast<int>(b.model.nodes.size() / 2)};
  b.model.scenes.push_back(scene);
  b.model.defaultScene = 0;
  tinygltf::Value::Object extras;
  extras["fps"] = tinygltf::Value(o.fps);
  extras["frameCount"] = tinygltf::Value(o.frames);
  extras["duration"] = tinygltf::Value(o.frames / o.fps);
  extras["scene"] = tinygltf::Value(std::string("bank"));
  extras["hash"] = tinygltf::Value(o.hash);
  b.model.asset.extras = tinygltf::Value(extras);
  std::filesystem::create_directories(glb.parent_path());
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&b.model, glb.string(), true, true, false, true))
    throw std::runtime_error("cannot write " + glb.string());
  // The still two-shot for it, as `animconv direct` writes it for a fixed camera.
  direction::writeShots(glb.parent_path() / "shots.json",
                        direction::fixedShots(scene::loadScene("scenes/bank.json"), direction::FigureTrack::load(glb)));
}

namespace {

render::AnimationClip writeAndLoad(const std::filesystem::path& dir) {
  const auto glb = dir / "animation.glb";
  writeSyntheticClip(glb);
  return render::AnimationClip::load(glb);
}

}  // namespace

SyntheticWorld::SyntheticWorld(const std::string& scratchName)
    : dir(scratchDir(scratchName)),
      scene(scene::loadScene("scenes/bank.json")),
      clip(writeAndLoad(dir)),
      world(clip, render::buildSet(scene.stage)),
      shots(direction::readShots(dir / "shots.json")) {}

render::CameraRig SyntheticWorld::camera(float aspect) const { return render::cameraOf(shots.shots.front(), aspect); }

}  // namespace animconv::test
