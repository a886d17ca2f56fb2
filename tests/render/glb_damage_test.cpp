// An animation.glb damaged one way at a time (an index to an accessor, bufferView, node or mesh
// that is not there, an accessor past its buffer, key times out of order, a value that is not
// a number, a frame count or rate out of range): loading it is one input error naming the
// index and what is wrong, never a crash or a clip read in part. `animconv render` on such a
// file exits 2 and leaves the run folder as it was.
#include <catch2/catch.hpp>

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/animation_clip.h"
#include "synthetic_clip.h"
#include "test_support.h"

using namespace animconv;
namespace fs = std::filesystem;

namespace {

tinygltf::Model loadModel(const fs::path& glb) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&model, &err, &warn, glb.string()));
  return model;
}

void saveModel(tinygltf::Model& model, const fs::path& glb) {
  tinygltf::TinyGLTF writer;
  REQUIRE(writer.WriteGltfSceneToFile(&model, glb.string(), true, true, false, true));
}

struct Damage {
  const char* what;
  std::function<void(tinygltf::Model&)> edit;
  std::string expected;  // in the error's message
};

// The first channel of the clip's animation and the accessor of its key times.
tinygltf::AnimationChannel& firstChannel(tinygltf::Model& m) { return m.animations.at(0).channels.at(0); }
tinygltf::Accessor& keyTimes(tinygltf::Model& m) {
  const auto& s = m.animations.at(0).samplers.at(static_cast<size_t>(firstChannel(m).sampler));
  return m.accessors.at(static_cast<size_t>(s.input));
}
float* floatsOf(tinygltf::Model& m, const tinygltf::Accessor& a) {
  const auto& bv = m.bufferViews.at(static_cast<size_t>(a.bufferView));
  return reinterpret_cast<float*>(m.buffers.at(static_cast<size_t>(bv.buffer)).data.data() + bv.byteOffset + a.byteOffset);
}

const std::vector<Damage> kDamages = {
    {"a channel's node that is not there", [](tinygltf::Model& m) { firstChannel(m).target_node = 999; },
     "channel 0: target node 999 does not exist"},
    {"a channel's sampler that is not there", [](tinygltf::Model& m) { firstChannel(m).sampler = 77; },
     "channel 0: sampler 77 does not exist"},
    {"a path glTF lacks", [](tinygltf::Model& m) { firstChannel(m).target_path = "colour"; },
     "expected a path of translation, rotation, scale or weights"},
    {"a sampler's accessor that is not there",
     [](tinygltf::Model& m) {
       m.animations.at(0).samplers.at(static_cast<size_t>(firstChannel(m).sampler)).input = 4000;
     },
     "accessor 4000 does not exist"},
    {"an accessor's bufferView that is not there", [](tinygltf::Model& m) { keyTimes(m).bufferView = 555; },
     "bufferView 555 does not exist"},
    {"an accessor past the end of its buffer", [](tinygltf::Model& m) { keyTimes(m).count = 1u << 20; },
     "reaches past the end of bufferView"},
    {"an accessor of more elements than any file has", [](tinygltf::Model& m) { keyTimes(m).count = size_t{1} << 40; },
     "more than any file has"},
    {"key times out of order",
     [](tinygltf::Model& m) {
       float* t = floatsOf(m, keyTimes(m));
       std::swap(t[1], t[2]);
     },
     "is not a finite time at or after the one before"},
    {"a key time that is not a number",
     [](tinygltf::Model& m) { floatsOf(m, keyTimes(m))[0] = std::numeric_limits<float>::quiet_NaN(); },
     "key time 0 is not a finite time"},
    {"a node's mesh that is not there", [](tinygltf::Model& m) { m.nodes.at(0).mesh = 321; },
     "node 0 '" },
    {"a frame count out of range", [](tinygltf::Model& m) { m.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"frameCount", tinygltf::Value(1e12)}}); },
     "asset.extras.frameCount: expected a whole number from 1 to 1000000"},
    {"a frame rate out of range", [](tinygltf::Model& m) { m.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"fps", tinygltf::Value(-5.0)}}); },
     "asset.extras.fps: expected a number above 0 up to 1000"},
};

}  // namespace

TEST_CASE("a damaged animation.glb is one input error naming the index and what is wrong", "[render]") {
  const fs::path dir = test::scratchDir("render-glb-damage");
  test::writeSyntheticClip(dir / "good.glb");
  REQUIRE_NOTHROW(render::AnimationClip::load(dir / "good.glb"));
  for (const Damage& d : kDamages) {
    INFO(d.what);
    tinygltf::Model model = loadModel(dir / "good.glb");
    d.edit(model);
    const fs::path glb = dir / "damaged.glb";
    saveModel(model, glb);
    try {
      render::AnimationClip::load(glb);
      FAIL("no error");
    } catch (const Error& e) {
      INFO(e.what());
      CHECK(e.isInputError());
      CHECK(std::string(e.what()).rfind(glb.string() + ": ", 0) == 0);
      CHECK_THAT(e.what(), Catch::Contains(d.expected));
    }
  }
}

TEST_CASE("animconv render on a damaged animation.glb exits 2 and leaves the folder as it was", "[render][cli]") {
  const fs::path dir = test::scratchDir("render-glb-damage-cli");
  test::writeSyntheticClip(dir / "animation.glb");
  tinygltf::Model model = loadModel(dir / "animation.glb");
  firstChannel(model).target_node = 999;
  saveModel(model, dir / "animation.glb");
  // A run folder has the lock file its stages left (docs/run-folder.md); this one was made by hand.
  writeFileAtomic(dir / ".animconv.lock", "");
  const test::FolderContents before = test::folderContents(dir);
  const auto r = test::runCommand(test::animconvBinary() + " render scenes/bank.json --quiet --resolution 32x18 --spp 1 --out " +
                                  dir.string());
  INFO(r.output);
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.output, Catch::StartsWith("animconv: " + (dir / "animation.glb").string() + ": animation"));
  CHECK_THAT(r.output, Catch::Contains("channel 0: target node 999 does not exist"));
  const std::string changes = test::folderChanges(before, test::folderContents(dir));
  INFO(changes);
  CHECK(changes.empty());
}

TEST_CASE("an animation.glb's hash is read from its JSON chunk alone, as loading it in full gives it", "[render]") {
  const fs::path dir = test::scratchDir("render-glb-hash");
  test::writeSyntheticClip(dir / "named.glb");
  const std::string named = render::AnimationClip::load(dir / "named.glb").hash;
  CHECK_FALSE(named.empty());
  CHECK(render::AnimationClip::hashOf(dir / "named.glb") == named);
  // Without asset.extras.hash the file's bytes are the animation's hash, as load() gives it.
  tinygltf::Model model = loadModel(dir / "named.glb");
  model.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"fps", tinygltf::Value(30.0)}});
  saveModel(model, dir / "unnamed.glb");
  const std::string unnamed = render::AnimationClip::load(dir / "unnamed.glb").hash;
  CHECK(unnamed != named);
  CHECK(render::AnimationClip::hashOf(dir / "unnamed.glb") == unnamed);
  // A file that is no glTF binary, or none at all, is load()'s input error.
  writeFileAtomic(dir / "text.glb", "not a glTF binary");
  CHECK_THROWS_WITH(render::AnimationClip::hashOf(dir / "text.glb"), Catch::Contains("not a readable glTF binary"));
  CHECK_THROWS_WITH(render::AnimationClip::hashOf(dir / "missing.glb"), Catch::Contains("no such file"));
}
