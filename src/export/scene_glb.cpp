#include "export/scene_glb.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/core.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "core/error.h"
#include "direction/animation_glb.h"
#include "export/gltf_buffer.h"
#include "render/camera.h"
#include "render/lights.h"
#include "render/set_builder.h"

namespace animconv::gltf_export {

namespace {

int addNode(tinygltf::Model& m, std::string name, int parent) {
  tinygltf::Node n;
  n.name = std::move(name);
  m.nodes.push_back(n);
  const int i = static_cast<int>(m.nodes.size()) - 1;
  if (parent >= 0) m.nodes[static_cast<size_t>(parent)].children.push_back(i);
  return i;
}

// The set's meshes, in world space, each with the renderer's colour as its base colour.
void addSet(tinygltf::Model& m, const scene::Scene& scene, int root) {
  for (const render::Mesh& mesh : render::buildSet(scene.stage)) {
    tinygltf::Material mat;
    mat.name = "set/" + mesh.material.name;
    const glm::vec3 c = mesh.material.albedo;
    mat.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    // Blinn-Phong's exponent as a roughness: alpha^2 = 2 / (n + 2).
    mat.pbrMetallicRoughness.roughnessFactor = std::clamp(std::sqrt(std::sqrt(2.0 / (mesh.material.shininess + 2.0))), 0.0, 1.0);
    m.materials.push_back(mat);
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.material = static_cast<int>(m.materials.size()) - 1;
    p.attributes["POSITION"] = addVec3(m, mesh.positions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.attributes["NORMAL"] = addVec3(m, mesh.normals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    p.indices = addIndices(m, mesh.indices);
    tinygltf::Mesh gm;
    gm.name = mat.name;
    gm.primitives.push_back(p);
    m.meshes.push_back(gm);
    const int node = addNode(m, mat.name, root);
    m.nodes[static_cast<size_t>(node)].mesh = static_cast<int>(m.meshes.size()) - 1;
  }
}

// The renderer's lights as point lights: a light's irradiance E at the stage centre, d away,
// is I / d^2 for an intensity I in candela.
void addLights(tinygltf::Model& m, const scene::Scene& scene, int root) {
  const render::LightRig rig = render::lightsFor(scene);
  for (size_t i = 0; i < rig.lights.size(); ++i) {
    const render::RenderLight& l = rig.lights[i];
    const float peak = std::max({l.irradiance.r, l.irradiance.g, l.irradiance.b, 1e-6f});
    tinygltf::Light light;
    light.name = fmt::format("light-{}", i);
    light.type = "point";
    light.color = {l.irradiance.r / peak, l.irradiance.g / peak, l.irradiance.b / peak};
    light.intensity = peak * l.referenceDistance2;
    tinygltf::Value::Object extras;
    extras["radius"] = tinygltf::Value(static_cast<double>(l.radius));
    extras["castsShadow"] = tinygltf::Value(l.castsShadow);
    extras["figuresOnly"] = tinygltf::Value(l.figuresOnly);
    light.extras = tinygltf::Value(extras);
    m.lights.push_back(light);
    const int node = addNode(m, light.name, root);
    auto& n = m.nodes[static_cast<size_t>(node)];
    n.translation = {l.position.x, l.position.y, l.position.z};
    tinygltf::Value::Object ext;
    ext["light"] = tinygltf::Value(static_cast<int>(m.lights.size()) - 1);
    n.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
  }
}

// A glTF camera looks down its node's -z with +y up.
glm::quat orientation(const render::CameraRig& rig) { return glm::quat_cast(glm::mat3(rig.right, rig.up, -rig.forward)); }

int addCamera(tinygltf::Model& m, const direction::Shot& shot, double aspect, const std::string& name) {
  tinygltf::Camera c;
  c.name = name;
  c.type = "perspective";
  c.perspective.yfov = shot.fovDegrees * M_PI / 180.0;
  c.perspective.aspectRatio = aspect;
  c.perspective.znear = 0.05;
  c.perspective.zfar = 100.0;
  m.cameras.push_back(c);
  return static_cast<int>(m.cameras.size()) - 1;
}

// The cut camera keyed at every frame, and each shot's camera standing still.
void addCameras(tinygltf::Model& m, const direction::ShotList& shots, int root) {
  const float aspect = static_cast<float>(shots.aspect);
  const int cut = addNode(m, "camera", root);
  m.nodes[static_cast<size_t>(cut)].camera = addCamera(m, shots.shots.front(), shots.aspect, "camera");
  std::vector<glm::vec3> positions;
  std::vector<glm::quat> rotations;
  for (int64_t f = 0; f < shots.frameCount; ++f) {
    const render::CameraRig rig = render::cameraOf(shots.at(f), aspect);
    positions.push_back(rig.eye);
    rotations.push_back(orientation(rig));
  }
  // The cut camera's field of view changes with the shot; glTF cannot animate it, so its
  // camera has the first shot's, and each shot's own camera node has its own.
  for (size_t i = 0; i < shots.shots.size(); ++i) {
    const direction::Shot& s = shots.shots[i];
    const std::string name = fmt::format("shot-{:02d} {}{}", i, s.kind, s.subject.empty() ? "" : " " + s.subject);
    const int node = addNode(m, name, root);
    const render::CameraRig rig = render::cameraOf(s, aspect);
    const glm::quat q = orientation(rig);
    auto& n = m.nodes[static_cast<size_t>(node)];
    n.camera = addCamera(m, s, shots.aspect, name);
    n.translation = {rig.eye.x, rig.eye.y, rig.eye.z};
    n.rotation = {q.x, q.y, q.z, q.w};
    tinygltf::Value::Object extras;
    extras["first"] = tinygltf::Value(static_cast<int>(s.first));
    extras["last"] = tinygltf::Value(static_cast<int>(s.last));
    n.extras = tinygltf::Value(extras);
  }
  // Keys on the conversation's own clock: its samplers' shared input accessor.
  auto anim = std::find_if(m.animations.begin(), m.animations.end(), [](const auto& a) { return a.name == "conversation"; });
  if (anim == m.animations.end() || anim->samplers.empty()) throw InputError("animation.glb has no animation 'conversation'");
  const int times = anim->samplers.front().input;
  if (m.accessors[static_cast<size_t>(times)].count != static_cast<size_t>(shots.frameCount))
    throw InputError("shots.json and animation.glb disagree on the frame count; run 'animconv direct' again");
  const int translation = addVec3(m, positions, 0, false), rotation = addQuat(m, rotations);
  for (const auto& [output, path] : {std::pair{translation, "translation"}, std::pair{rotation, "rotation"}}) {
    tinygltf::AnimationSampler sampler;
    sampler.input = times;
    sampler.output = output;
    sampler.interpolation = "STEP";  // a cut is a cut, not a move between two shots
    anim->samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim->samplers.size()) - 1;
    channel.target_node = cut;
    channel.target_path = path;
    anim->channels.push_back(channel);
  }
}

}  // namespace

std::string buildSceneGlb(const scene::Scene& scene, const std::filesystem::path& animationGlb,
                          const direction::ShotList& shots) {
  const std::string src = animationGlb.string();
  tinygltf::Model m = direction::readAnimationGlb(animationGlb);
  if (m.buffers.size() != 1) throw InputError(src + ": expected one buffer");
  if (m.scenes.empty()) m.scenes.emplace_back(), m.defaultScene = 0;
  auto& roots = m.scenes[static_cast<size_t>(std::max(0, m.defaultScene))].nodes;
  for (const char* name : {"set", "lights", "cameras"}) roots.push_back(addNode(m, name, -1));
  const size_t n = roots.size();
  addSet(m, scene, roots[n - 3]);
  addLights(m, scene, roots[n - 2]);
  addCameras(m, shots, roots[n - 1]);
  m.buffers[0].uri.clear();
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw Error("export: tinygltf could not write the scene");
  return out.str();
}

}  // namespace animconv::gltf_export
