// A scene's own gestures (behavior::withSceneGestures): the pharmacy's `gestures` section gives
// its concepts their iconic and metaphoric gestures through the real stages, and without it
// those words get beats at most; the merge keeps the dictionary's other entries and replaces
// the one a scene names.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <set>

#include "behavior/gesture_dictionary.h"
#include "behavior/score.h"
#include "core/atomic_file.h"
#include "core/model_files.h"
#include "scene/scene.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace animconv;
using namespace animconv::behavior;

namespace {

const std::set<std::string> kPharmacyConcepts{"medicine", "give", "fever"};

Score behaveOn(const fs::path& scene, const std::string& name) {
  const fs::path dir = test::scratchDir("scene-gestures-" + name);
  const auto r = test::runCommand(test::animconvBinary() + " run '" + scene.string() +
                                  "' --quiet --stop-before animate --out '" + dir.string() + "'");
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const scene::Scene s = scene::loadScene(scene);
  return readScore(dir / "score.json", &s);
}

}  // namespace

TEST_CASE("the pharmacy's own gestures come from its scene, and without them its concepts get none") {
  const Score with = behaveOn("scenes/pharmacy.json", "with");
  const scene::Scene scene = scene::loadScene("scenes/pharmacy.json");
  const GestureDictionary dictionary =
      withSceneGestures(loadGestureDictionary(findModelFile(scene.file, "gestures.json")), scene);
  int own = 0;
  for (const auto& a : with.agents)
    for (const auto& g : a.gestures) {
      if (!kPharmacyConcepts.count(g.conceptName) || g.type == "beat") continue;
      INFO(a.agent << "'s " << g.type << " for " << g.conceptName);
      const GesturePrototype* p = dictionary.find(g.conceptName);
      REQUIRE(p != nullptr);
      CHECK(g.type == p->type);
      CHECK(g.hands == p->hands);
      ++own;
    }
  CHECK(own >= 2);

  nlohmann::json j = nlohmann::json::parse(readFile("scenes/pharmacy.json"));
  j.erase("gestures");
  const fs::path bare = test::scratchDir("scene-gestures-bare-scene") / "pharmacy.json";
  writeFileAtomic(bare, j.dump(2) + "\n");
  const Score without = behaveOn(bare, "without");
  for (const auto& a : without.agents)
    for (const auto& g : a.gestures) {
      INFO(a.agent << "'s " << g.type << " for " << g.conceptName);
      if (kPharmacyConcepts.count(g.conceptName)) CHECK(g.type == "beat");
    }
}

TEST_CASE("a scene's gesture replaces the dictionary's for its concept and keeps the others") {
  nlohmann::json j = nlohmann::json::parse(readFile("scenes/bank.json"));
  j["gestures"]["check"] = nlohmann::json::parse(R"({"type": "iconic", "hands": "right", "strokeDuration": 0.3,
    "trajectory": [{"at": 0, "right": {"height": "chest", "handshape": "pen"}},
                   {"at": 1, "right": {"height": "abdomen", "handshape": "pen"}}]})");
  const fs::path path = test::scratchDir("scene-gestures-replace") / "bank.json";
  writeFileAtomic(path, j.dump(2) + "\n");
  const scene::Scene scene = scene::loadScene(path);
  const GestureDictionary models = loadGestureDictionary("models/gestures.json");
  const GestureDictionary merged = withSceneGestures(models, scene);
  REQUIRE(merged.find("check") != nullptr);
  CHECK(merged.find("check")->hands == "right");
  CHECK(merged.find("check")->strokeDuration == 0.3);
  CHECK(models.find("check")->hands == "both");
  CHECK(merged.gestures.size() == models.gestures.size());
  CHECK(merged.find("account")->meaning == models.find("account")->meaning);
}
