// The loader motion uses: the committed models read back with every H-Anim joint, limit,
// measure and morph target, and clear located errors for missing or malformed files.
#include <fstream>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "figure/figure_model.h"
#include "figure/head.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::figure;

TEST_CASE("the committed figures load with every H-Anim joint and the face's targets") {
  for (const char* model : {"models/jack-tall.glb", "models/jack-stout.glb"}) {
    const FigureModel f = loadFigureModel(model);
    CHECK(f.joints.front().name == "humanoid_root");
    CHECK(f.joints.front().parent == -1);
    for (const std::string& name : requiredJointNames()) CHECK(f.find(name).has_value());
    for (size_t i = 1; i < f.joints.size(); ++i) CHECK(f.joints[i].parent < int(i));  // parents first
    CHECK(f.targetNames == faceTargetNames());
    CHECK(f.morphJoints().size() == 5);  // face, two eyelids, two brows
    CHECK(f.joint("skullbase").hasMorphTargets);
    CHECK(f.jawOpeningDegrees.at("viseme_D") > f.jawOpeningDegrees.at("viseme_C"));
    CHECK(f.joint("l_elbow").segmentLength == Approx(0.146 * f.measures.height).margin(0.002));
    CHECK(f.joint("l_elbow").limits->x[0] == Approx(-150));
  }
}

TEST_CASE("Gilbert's figure is taller and slimmer than George's") {
  const FigureModel tall = loadFigureModel("models/jack-tall.glb");
  const FigureModel stout = loadFigureModel("models/jack-stout.glb");
  CHECK(tall.model == "jack-tall");
  CHECK(stout.model == "jack-stout");
  CHECK(tall.measures.height > stout.measures.height + 0.1);
  CHECK(tall.measures.eyeHeight > stout.measures.eyeHeight);
  CHECK(tall.measures.armLength > stout.measures.armLength);
  CHECK(tall.measures.eyeHeight == Approx(0.94 * tall.measures.height).margin(0.02 * tall.measures.height));
  // Stouter: broader shoulders relative to stature.
  CHECK(stout.measures.shoulderWidth / stout.measures.height > tall.measures.shoulderWidth / tall.measures.height);
}

TEST_CASE("the right side's ranges of motion mirror the left's") {
  const FigureModel f = loadFigureModel("models/jack-tall.glb");
  for (const ModelJoint& j : f.joints) {
    if (j.name.rfind("l_", 0) != 0) continue;
    const ModelJoint& r = f.joint("r_" + j.name.substr(2));
    CHECK(r.limits->x == j.limits->x);
    CHECK(r.limits->y[0] == Approx(-j.limits->y[1]));
    CHECK(r.limits->z[1] == Approx(-j.limits->z[0]));
    CHECK(r.restTranslation.y == Approx(j.restTranslation.y));
  }
}

TEST_CASE("a missing figure model is an input error naming the file") {
  try {
    loadFigureModel("models/no-such-figure.glb");
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK_THAT(e.what(), Catch::Contains("models/no-such-figure.glb") && Catch::Contains("not found"));
  }
}

TEST_CASE("a file that is not glTF is an error naming the file") {
  const auto dir = test::scratchDir("figure-malformed");
  const auto path = dir / "broken.glb";
  std::ofstream(path) << "glTF? no, just text";
  try {
    loadFigureModel(path);
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK_THAT(e.what(), Catch::Contains("broken.glb") && Catch::Contains("not a readable glTF"));
  }
}

namespace {
std::string errorOfEdited(const std::string& name, void (*edit)(tinygltf::Model&)) {
  FigureModel f = loadFigureModel("models/jack-stout.glb");
  edit(f.gltf);
  const auto path = test::scratchDir("figure-edited-" + name) / (name + ".glb");
  tinygltf::TinyGLTF writer;
  REQUIRE(writer.WriteGltfSceneToFile(&f.gltf, path.string(), true, true, false, true));
  try {
    loadFigureModel(path);
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK_THAT(e.what(), Catch::Contains(name + ".glb"));
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("a figure without a joint's limits or with a joint missing is a located error") {
  CHECK_THAT(errorOfEdited("no-limits", [](tinygltf::Model& m) { m.nodes[3].extras = tinygltf::Value(); }),
             Catch::Contains("nodes[3].extras.limits: missing"));
  CHECK_THAT(errorOfEdited("bad-range",
                           [](tinygltf::Model& m) {
                             auto o = m.nodes[4].extras.Get<tinygltf::Value::Object>();
                             auto l = o["limits"].Get<tinygltf::Value::Object>();
                             l["y"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(10.0), tinygltf::Value(-10.0)});
                             o["limits"] = tinygltf::Value(l);
                             m.nodes[4].extras = tinygltf::Value(o);
                           }),
             Catch::Contains("nodes[4].extras.limits.y: expected min <= max"));
  CHECK_THAT(errorOfEdited("renamed",
                           [](tinygltf::Model& m) {
                             for (auto& n : m.nodes)
                               if (n.name == "l_radiocarpal") n.name = "l_wrist";
                           }),
             Catch::Contains("missing the H-Anim joint 'l_radiocarpal'"));
}
