// Blender's own glTF importer, headless, opens both committed models and an animation.glb
// written by `animconv animate`. Blender is too large for CI's package list: without Debian's
// /usr/bin/blender the test reports itself skipped. It runs that Blender in a clean
// environment: the importer needs numpy, and Blender finds Python modules through the first
// python3 on PATH (a virtualenv's or pyenv's would have no numpy), so the caller's shell must
// not decide what it runs.
#include <catch2/catch.hpp>

#include <regex>

#include "behavior/score.h"
#include "synthetic_score.h"
#include "test_support.h"

using namespace animconv;

namespace {

constexpr const char* kBlender = "/usr/bin/blender";  // Debian's package

// Blender with nothing of the caller's environment: Debian's PATH and a scratch HOME, so no
// user preferences or add-ons take part either.
std::string cleanBlender(const std::filesystem::path& home) {
  return "env -i PATH=/usr/bin:/bin LANG=C.UTF-8 HOME=" + home.string() + " " + kBlender +
         " -b --factory-startup --python-exit-code 1";
}

// The JSON line scripts/blender/import-gltf.py prints for `file`.
std::string importLine(const std::string& output, const std::string& file) {
  const std::string key = "gltf-import {\"file\": \"" + file + "\"";
  const size_t at = output.find(key);
  if (at == std::string::npos) return {};
  return output.substr(at + 12, output.find('\n', at) - at - 12);
}

int field(const std::string& json, const std::string& name) {
  std::smatch m;
  return std::regex_search(json, m, std::regex("\"" + name + "\": ([0-9]+)")) ? std::stoi(m[1].str()) : -1;
}

}  // namespace

TEST_CASE("Blender imports both models and animation.glb with its glTF importer, when blender is installed") {
  if (!std::filesystem::exists(kBlender))
    test::skip(std::string(kBlender) + " is not installed (Debian: apt-get install blender python3-numpy)");
  const auto dir = test::scratchDir("motion-blender");
  behavior::writeScore(dir / "score.json", motion::test::bankScore(1.0));
  const auto animate = test::runCommand(test::animconvBinary() + " animate scenes/bank.json --quiet --out " + dir.string());
  REQUIRE(animate.exitCode == 0);
  const std::string animation = (dir / "animation.glb").string();

  const auto r = test::runCommand(cleanBlender(dir) + " --python scripts/blender/import-gltf.py -- "
                                  "models/jack-tall.glb models/jack-stout.glb " + animation);
  INFO(r.output);
  CHECK(r.exitCode == 0);
  for (const char* model : {"models/jack-tall.glb", "models/jack-stout.glb"}) {
    const std::string info = importLine(r.output, model);
    INFO(model << ": " << info);
    CHECK(field(info, "objects") >= 60);   // every H-Anim joint a node, as in the file
    CHECK(field(info, "shapeKeys") >= 8);  // the face's morph targets
  }
  const std::string info = importLine(r.output, animation);
  INFO("animation.glb: " << info);
  CHECK(field(info, "objects") >= 120);   // both figures under their agents' nodes
  CHECK(field(info, "actions") >= 2);
  CHECK(field(info, "keyframes") > 1000);
  WARN("Blender: " << info);
}
