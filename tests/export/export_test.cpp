// animconv export: scene.glb holds animation.glb's figures and animation, the set with its
// colours, the lights as KHR_lights_punctual and shots.json's camera keyed at every frame; the
// Khronos validator reports no error, and the camera at each frame is its shot's.
#include <catch2/catch.hpp>

#include <tiny_gltf.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "bank_run.h"
#include "core/atomic_file.h"
#include "scene/scene.h"

using namespace animconv;

namespace {

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[static_cast<size_t>(accessor)];
  const auto& v = m.bufferViews[static_cast<size_t>(a.bufferView)];
  const size_t n = a.count * (a.type == TINYGLTF_TYPE_VEC4 ? 4 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : 1);
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
  return out;
}

}  // namespace

TEST_CASE("animconv export writes the whole scene as glTF that the Khronos validator accepts", "[export]") {
  const auto dir = test::copyOfDirectedBankRun("export-bank");
  const auto r = test::animconvIn("export scenes/bank.json --quiet", dir);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const auto v = test::runCommand("node scripts/node/validate-gltf.js " + (dir / "scene.glb").string());
  INFO(v.output);
  CHECK(v.exitCode == 0);
  CHECK(v.output.find(" 0 errors") != std::string::npos);

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&m, &err, &warn, (dir / "scene.glb").string()));
  const auto& run = test::bankRun();
  // The figures are animation.glb's.
  CHECK(nodeNamed(m, "Gilbert/skullbase") >= 0);
  CHECK(nodeNamed(m, "George/r_radiocarpal") >= 0);
  // The set: floor, wall and the props, coloured as the scene says.
  const int set = nodeNamed(m, "set");
  REQUIRE(set >= 0);
  CHECK(m.nodes[static_cast<size_t>(set)].children.size() >= 4);
  bool counter = false;
  for (int c : m.nodes[static_cast<size_t>(set)].children) {
    const auto& mesh = m.meshes[static_cast<size_t>(m.nodes[static_cast<size_t>(c)].mesh)];
    const auto& mat = m.materials[static_cast<size_t>(mesh.primitives[0].material)];
    if (mat.name.find("counter") != std::string::npos) {
      counter = true;
      CHECK(mat.pbrMetallicRoughness.baseColorFactor[0] > mat.pbrMetallicRoughness.baseColorFactor[2]);  // wood, not blue
    }
  }
  CHECK(counter);
  // The lights.
  CHECK(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_lights_punctual") != m.extensionsUsed.end());
  CHECK(m.lights.size() == 3);  // the default key, fill and rim
  // The camera: keyed at every frame, STEP, standing where each frame's shot stands.
  const int camera = nodeNamed(m, "camera");
  REQUIRE(camera >= 0);
  CHECK(m.nodes[static_cast<size_t>(camera)].camera >= 0);
  const auto& anim = *std::find_if(m.animations.begin(), m.animations.end(), [](const auto& a) { return a.name == "conversation"; });
  std::vector<float> t, q;
  for (const auto& ch : anim.channels)
    if (ch.target_node == camera) {
      const auto& s = anim.samplers[static_cast<size_t>(ch.sampler)];
      CHECK(s.interpolation == "STEP");
      CHECK(m.accessors[static_cast<size_t>(s.input)].count == static_cast<size_t>(run.shots.frameCount));
      (ch.target_path == "translation" ? t : q) = floats(m, s.output);
    }
  REQUIRE(t.size() == static_cast<size_t>(run.shots.frameCount) * 3);
  REQUIRE(q.size() == static_cast<size_t>(run.shots.frameCount) * 4);
  for (const auto& shot : run.shots.shots)
    for (int64_t f : {shot.first, shot.last}) {
      const size_t i = static_cast<size_t>(f);
      INFO(shot.kind << " shot, frame " << f);
      CHECK(t[3 * i] == Approx(shot.position[0]).margin(1e-5));
      CHECK(t[3 * i + 1] == Approx(shot.position[1]).margin(1e-5));
      CHECK(t[3 * i + 2] == Approx(shot.position[2]).margin(1e-5));
      // A glTF camera looks down its -z: toward the shot's target.
      const glm::quat rot(q[4 * i + 3], q[4 * i], q[4 * i + 1], q[4 * i + 2]);
      const glm::vec3 look = rot * glm::vec3(0, 0, -1);
      const glm::vec3 want = glm::normalize(glm::vec3(shot.target[0], shot.target[1], shot.target[2]) -
                                            glm::vec3(shot.position[0], shot.position[1], shot.position[2]));
      CHECK(glm::dot(look, want) > 0.9999f);
    }
  // One still camera per shot as well.
  CHECK(m.cameras.size() == run.shots.shots.size() + 1);
}
