// The key that decides whether a frame on disk is kept: it follows the whole stage and render
// sections of the scene and every frame setting, and nothing the frames do not show.
#include <catch2/catch.hpp>

#include <functional>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "render/frame_key.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::render;

namespace {

// The bank scene with one change made to its JSON.
scene::Scene bankWith(const std::function<void(Json&)>& change) {
  Json j = Json::parse(readFile("scenes/bank.json"));
  change(j);
  return scene::loadSceneText(j.dump(2), "bank-changed.json");
}

FrameSettings smallFrame() {
  FrameSettings s;
  s.width = 96;
  s.height = 54;
  s.spp = 2;
  return s;
}

}  // namespace

TEST_CASE("the frames' key changes with any value of the stage or render section", "[render]") {
  const scene::Scene bank = scene::loadScene("scenes/bank.json");
  const std::string key = renderSettingsKey(bank, smallFrame());
  CHECK(key.rfind("96x54 spp2 ", 0) == 0);
  // The same scene written otherwise (spacing, key order) has the same key.
  CHECK(renderSettingsKey(bankWith([](Json&) {}), smallFrame()) == key);

  const std::vector<std::function<void(Json&)>> changes = {
      [](Json& j) { j["stage"]["props"][1]["rotation"] = 13; },
      [](Json& j) { j["stage"]["floor"]["color"][0] = 0.33; },
      [](Json& j) { j["stage"]["lights"] = Json::parse(R"([{"kind": "key", "position": [1, 3, 2]}])"); },
      [](Json& j) { j["render"]["fps"] = 25; },
      [](Json& j) { j["agents"][0]["position"] = Json::array({-0.8, 0, 0.1}); },
      [](Json& j) { j["seed"] = 7; },
  };
  for (size_t i = 0; i < changes.size(); ++i) {
    INFO("change " << i);
    CHECK(renderSettingsKey(bankWith(changes[i]), smallFrame()) != key);
  }
  // The encoder's quality is not in the frames.
  CHECK(renderSettingsKey(bankWith([](Json& j) { j["render"]["crf"] = 30; }), smallFrame()) == key);
}

TEST_CASE("the frames' key changes with every frame setting, not only size and samples", "[render]") {
  const scene::Scene bank = scene::loadScene("scenes/bank.json");
  const std::string key = renderSettingsKey(bank, smallFrame());
  const std::vector<std::function<void(FrameSettings&)>> changes = {
      [](FrameSettings& s) { s.aoSamples = 2; },
      [](FrameSettings& s) { s.aoDistance = 0.25f; },
      [](FrameSettings& s) { s.seed = 2; },
      [](FrameSettings& s) { s.height = 60; },
  };
  for (size_t i = 0; i < changes.size(); ++i) {
    INFO("change " << i);
    FrameSettings s = smallFrame();
    changes[i](s);
    CHECK(renderSettingsKey(bank, s) != key);
  }
}

TEST_CASE("the render and the mux's check take a frame size's key from the same settings", "[render]") {
  const scene::Scene bank = scene::loadScene("scenes/bank.json");
  const FrameSettings s = frameSettingsFor(bank, 96, 54, 2);
  CHECK(s.seed == bank.seed);
  CHECK(frameKeyFor("clip-1", bank, 96, 54, 2) == FrameKey{"clip-1", renderSettingsKey(bank, s)});
}

TEST_CASE("under 4 spp the set layer takes 4 still samples and 16 set rays per film sample, from 4 spp the full 16 and 64",
          "[render]") {
  const scene::Scene bank = scene::loadScene("scenes/bank.json");
  const FrameSettings preview = frameSettingsFor(bank, 640, 360, 1);
  CHECK(preview.stillSamples() == 4);
  CHECK(preview.setRaysPerPixel == 16);
  CHECK(preview.setRaysPerSample() == 4);  // a frame's own set rays per sample: those of full quality
  const FrameSettings two = frameSettingsFor(bank, 640, 360, 2);
  CHECK(two.stillSamples() == 8);
  CHECK(two.setRaysPerSample() == 4);
  for (const int spp : {4, 16, 64}) {
    INFO(spp << " spp");
    const FrameSettings s = frameSettingsFor(bank, 640, 360, spp);
    CHECK(s.stillSamplesPerPixel == FrameSettings{}.stillSamplesPerPixel);
    CHECK(s.setRaysPerPixel == FrameSettings{}.setRaysPerPixel);
  }
  CHECK(frameSettingsFor(bank, 640, 360, 4).setRaysPerSample() == 4);
  const FrameSettings three = frameSettingsFor(bank, 640, 360, 3);  // the last count under the full plate
  CHECK(three.stillSamples() == 12);
  CHECK(three.setRaysPerPixel == 48);
  CHECK(frameSettingsFor(bank, 640, 360, 1024).stillSamples() == 1024);  // a reference: a still sample each
}
