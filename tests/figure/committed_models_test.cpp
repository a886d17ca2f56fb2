// The committed models/*.glb: up to date with their generator, valid glTF by the Khronos
// validator, closed smooth surfaces standing on the floor.
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "figure/figure_model.h"
#include "figure/generator.h"
#include "figure/kinematics.h"
#include "gltf_reading.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::figure;

namespace {

struct Glb {
  nlohmann::json json;
  std::string bin;
  size_t binOffset = 0;  // where bin starts in the file
};

Glb splitGlb(const std::string& bytes) {
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const size_t jsonLength = u32(12), binAt = 20 + jsonLength;
  return {nlohmann::json::parse(bytes.substr(20, jsonLength)), bytes.substr(binAt + 8, u32(binAt)), binAt + 8};
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a)); }

bool sameJson(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return near(a.get<double>(), b.get<double>());
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !sameJson(it.value(), b[it.key()])) return false;
    return true;
  }
  if (a.is_array()) {
    for (size_t i = 0; i < a.size(); ++i)
      if (!sameJson(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

// The same model but for the last bits of some floats: a build at another optimisation level
// (the sanitizers' -O2 beside the release -O3) writes some of the eyelids' floats one place
// apart, while a stale model differs far more. Float views are compared value by value,
// every other byte exactly.
bool sameModel(const std::string& written, const std::string& committed) {
  if (written == committed) return true;
  const Glb a = splitGlb(written), b = splitGlb(committed);
  if (!sameJson(a.json, b.json) || a.bin.size() != b.bin.size()) return false;
  std::set<int> floatViews;
  for (const auto& acc : a.json["accessors"])
    if (acc.value("componentType", 0) == 5126) floatViews.insert(acc.value("bufferView", -1));
  for (size_t v = 0; v < a.json["bufferViews"].size(); ++v) {
    const auto& view = a.json["bufferViews"][v];
    const size_t at = view.value("byteOffset", size_t{0}), length = view["byteLength"];
    if (!floatViews.count(static_cast<int>(v))) {
      if (a.bin.compare(at, length, b.bin, at, length) != 0) return false;
      continue;
    }
    for (size_t i = at; i + 4 <= at + length; i += 4) {
      float x = 0, y = 0;
      std::memcpy(&x, a.bin.data() + i, 4);
      std::memcpy(&y, b.bin.data() + i, 4);
      if (!near(x, y)) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("the committed models are what the generator writes (regenerate with scripts/make-models)") {
  const auto dir = test::scratchDir("figure-regenerated");
  const auto written = writeFigureModels("models/figures.json", dir);
  REQUIRE(written.size() == 3);
  for (const auto& path : written) {
    INFO("stale: models/" << path.filename().string() << " differs from the generator's output; run scripts/make-models");
    CHECK(sameModel(readFile(path), readFile("models" / path.filename())));
  }
}

TEST_CASE("a model a float's last bit apart is the same, one a tenth of a millimetre apart is stale") {
  const std::string committed = readFile("models/jack-slight.glb");
  const Glb glb = splitGlb(committed);
  // The first vertex's x of the first mesh's positions.
  const size_t position = glb.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const size_t view = glb.json["accessors"][position]["bufferView"];
  const size_t at = glb.binOffset + glb.json["bufferViews"][view].value("byteOffset", size_t{0});
  auto moved = [&](float by) {
    std::string copy = committed;
    float x = 0;
    std::memcpy(&x, copy.data() + at, 4);
    x = by == 0 ? std::nextafter(x, 1.0f) : x + by;
    std::memcpy(copy.data() + at, &x, 4);
    return copy;
  };
  CHECK(sameModel(moved(0), committed));
  CHECK_FALSE(sameModel(moved(1e-4f), committed));
}

TEST_CASE("the committed models pass the Khronos glTF validator with no errors") {
  REQUIRE_FALSE(test::runCommand("node --version").exitCode);
  INFO("the validator is installed by scripts/setup (npm install in scripts/node)");
  REQUIRE(std::filesystem::is_directory("scripts/node/node_modules/gltf-validator"));
  const auto r = test::runCommand(
      "node scripts/node/validate-gltf.js models/jack-tall.glb models/jack-stout.glb models/jack-slight.glb");
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.output, Catch::Contains("jack-tall.glb: 0 errors") && Catch::Contains("jack-stout.glb: 0 errors") &&
                           Catch::Contains("jack-slight.glb: 0 errors"));
}

TEST_CASE("the three figures differ in build: stature, shoulders and reach apart by a few centimetres") {
  const char* models[] = {"models/jack-tall.glb", "models/jack-stout.glb", "models/jack-slight.glb"};
  std::vector<Measures> m;
  for (const char* model : models) m.push_back(loadFigureModel(model).measures);
  for (size_t i = 0; i < m.size(); ++i)
    for (size_t j = i + 1; j < m.size(); ++j) {
      INFO(models[i] << " against " << models[j]);
      CHECK(std::fabs(m[i].height - m[j].height) > 0.05);
      CHECK(std::fabs(m[i].shoulderWidth - m[j].shoulderWidth) > 0.01);
      CHECK(std::fabs(m[i].armLength - m[j].armLength) > 0.01);
    }
}

TEST_CASE("every segment is a closed, consistently oriented surface with unit normals") {
  const FigureModel f = loadFigureModel("models/jack-stout.glb");
  size_t primitives = 0;
  for (const tinygltf::Mesh& mesh : f.gltf.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) {
      const auto idx = gltfread::readIndices(f.gltf, p.indices);
      std::map<std::pair<uint32_t, uint32_t>, int> directed;
      for (size_t t = 0; t + 2 < idx.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++directed[{idx[t + k], idx[t + (k + 1) % 3]}];
      bool closed = true;
      for (const auto& [edge, count] : directed)
        if (count != 1 || directed.count({edge.second, edge.first}) != 1) closed = false;
      INFO(mesh.name << " / " << f.gltf.materials[size_t(p.material)].name);
      CHECK(closed);
      for (const glm::vec3& n : gltfread::readVec3(f.gltf, p.attributes.at("NORMAL"))) {
        if (std::fabs(glm::length(n) - 1.0f) > 1e-4f) {
          CHECK(glm::length(n) == Approx(1.0f));
          break;
        }
      }
      ++primitives;
    }
  CHECK(primitives > 60);
}

TEST_CASE("the figures stand on the floor and are as tall as their stature") {
  for (const char* model : {"models/jack-tall.glb", "models/jack-stout.glb", "models/jack-slight.glb"}) {
    const FigureModel f = loadFigureModel(model);
    const auto world = f.skeleton().forward(f.skeleton().restPose());
    float lo = 1e9f, hi = -1e9f;
    for (size_t j = 0; j < f.joints.size(); ++j) {
      const tinygltf::Node& node = f.gltf.nodes[size_t(f.joints[j].node)];
      if (node.mesh < 0) continue;
      for (const tinygltf::Primitive& p : f.gltf.meshes[size_t(node.mesh)].primitives)
        for (const glm::vec3& v : gltfread::readVec3(f.gltf, p.attributes.at("POSITION"))) {
          const float y = float((world[j] * glm::dvec4(glm::dvec3(v), 1.0)).y);
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
    }
    INFO(model);
    CHECK(lo == Approx(0.0).margin(0.003));
    CHECK(hi == Approx(f.measures.height).margin(0.012));
  }
}
