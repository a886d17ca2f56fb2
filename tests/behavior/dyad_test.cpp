// The 24-state dyad model (§4.8): node probabilities are sub-matrix probabilities relative
// to the state they are entered in; per-role tables, replaceable in the scene.
#include <catch2/catch.hpp>

#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "behavior/dyad.h"
#include "core/error.h"
#include "bank_scene.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::behavior;

TEST_CASE("the 24 states of the dyad form a distribution") {
  const auto s = test::bankScene();
  const auto m = DyadModel::load(s, "models/gaze-defaults.json");
  double sum = 0;
  int states = 0;
  for (const auto& holder : {"Gilbert", "George"})
    for (auto a : {Activity::Talking, Activity::BothTalking, Activity::Pausing})
      for (auto g : {DyadGaze::Mutual, DyadGaze::HolderOnly, DyadGaze::OtherOnly, DyadGaze::Neither}) {
        const double p = m.stateProbability(holder, a, g);
        CHECK(p >= 0);
        sum += p;
        ++states;
      }
  CHECK(states == 24);
  CHECK(sum == Approx(1));
}

TEST_CASE("node probabilities are the sub-matrices of the holder's table") {
  const auto s = test::bankScene();
  const auto m = DyadModel::load(s, "models/gaze-defaults.json");
  const FloorTable& t = m.tableOf("Gilbert");   // the teller's table
  const auto p = m.nodeProbabilities("Gilbert");
  const double tm = t.weight(Activity::Talking, DyadGaze::Mutual), th = t.weight(Activity::Talking, DyadGaze::HolderOnly);
  const double to = t.weight(Activity::Talking, DyadGaze::OtherOnly), tn = t.weight(Activity::Talking, DyadGaze::Neither);
  CHECK(p.accent == Approx((tm + th) / (tm + th + to + tn)));
  CHECK(p.beginningOfTurn == Approx(1 - p.accent));
  CHECK(p.question == Approx(tm / (tm + to)));
  CHECK(p.questionListener == Approx(tm / (tm + th)));
  // "within-turn": the holder looks at the other while having the floor and pausing.
  const double pm = t.weight(Activity::Pausing, DyadGaze::Mutual), ph = t.weight(Activity::Pausing, DyadGaze::HolderOnly);
  const double po = t.weight(Activity::Pausing, DyadGaze::OtherOnly), pn = t.weight(Activity::Pausing, DyadGaze::Neither);
  CHECK(p.withinTurn == Approx((pm + ph) / (pm + ph + po + pn)));
  CHECK(p.backChannel == Approx(pm / (pm + ph)));
  CHECK(p.backChannelUnsignalled == Approx(po / (po + pn)));
  // §4.7: the listener's back-channel is less likely when the speaker gave no signal.
  CHECK(p.backChannelUnsignalled < p.backChannel);
  CHECK(p.backChannelNodUnsignalled < p.backChannelNod);
  // The probabilities change with the floor holder (at each turn change).
  CHECK(m.nodeProbabilities("George").accent != Approx(p.accent));
}

TEST_CASE("an agent's gaze table in the scene replaces its role's") {
  const auto s = test::bankScene([](nlohmann::json& j) {
    j["agents"][1]["gaze"] = {{"states", {{"talking", {{"mutual", 1}, {"holderOnly", 0}, {"otherOnly", 0}, {"neither", 0}}}}}};
  });
  const auto m = DyadModel::load(s, "models/gaze-defaults.json");
  CHECK(m.nodeProbabilities("George").accent == 1);
  CHECK(m.nodeProbabilities("George").beginningOfTurn == 0);
  // What the scene does not give stays the role's.
  const auto base = DyadModel::load(test::bankScene(), "models/gaze-defaults.json");
  CHECK(m.nodeProbabilities("George").withinTurn == base.nodeProbabilities("George").withinTurn);
}

TEST_CASE("a bad gaze table is one located error") {
  // The scene's gaze table is parsed with the scene (scene/gaze_table.h): loading it fails.
  try {
    test::bankScene([](nlohmann::json& j) {
      j["agents"][0]["gaze"] = {{"states", {{"talking", {{"mutual", -1}, {"holderOnly", 0}, {"otherOnly", 0}, {"neither", 0}}}}}};
    });
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.jsonPath() == "agents[0].gaze.states.talking.mutual");
    CHECK(e.loc().line > 0);
  }
  const auto unknownRole = test::bankScene([](nlohmann::json& j) { j["agents"][0]["role"] = "juggler"; });
  CHECK_THROWS_WITH(DyadModel::load(unknownRole, "models/gaze-defaults.json"),
                    Catch::Contains("no gaze table for the role 'juggler'"));
}

TEST_CASE("the bystanders' table of gaze-defaults.json: read strictly, each problem one located error") {
  std::ifstream in("models/gaze-defaults.json");
  const nlohmann::json defaults = nlohmann::json::parse(in);
  const auto scene = test::bankScene();
  const auto dir = test::scratchDir("dyad-bystanders");
  auto loadWith = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = defaults;
    edit(j);
    const auto file = dir / "gaze-defaults.json";
    std::ofstream(file) << j.dump(2);
    return DyadModel::load(scene, file);
  };
  CHECK(loadWith([](nlohmann::json&) {}).bystanders().looksAtSpeaker == defaults["bystanders"]["looksAtSpeaker"]);
  auto errorOf = [&](const std::function<void(nlohmann::json&)>& edit) -> Error {
    try {
      loadWith(edit);
    } catch (const Error& e) {
      return e;
    }
    FAIL("no error");
    throw;
  };
  const Error missing = errorOf([](nlohmann::json& j) { j["bystanders"].erase("backChannelNod"); });
  CHECK(missing.jsonPath() == "bystanders");
  CHECK(std::string(missing.what()).find("backChannelNod") != std::string::npos);
  CHECK(missing.loc().line > 0);
  const Error range = errorOf([](nlohmann::json& j) { j["bystanders"]["speakerGlances"] = 1.5; });
  CHECK(range.jsonPath() == "bystanders.speakerGlances");
  const Error unknown = errorOf([](nlohmann::json& j) { j["bystanders"]["glare"] = 0.1; });
  CHECK(std::string(unknown.what()).find("glare") != std::string::npos);
  const Error absent = errorOf([](nlohmann::json& j) { j.erase("bystanders"); });
  CHECK(std::string(absent.what()).find("bystanders") != std::string::npos);
}

TEST_CASE("roles beyond the bank's have gaze tables: manager, doctor, bystander") {
  for (const char* role : {"manager", "doctor", "bystander"}) {
    const auto s = test::bankScene([&](nlohmann::json& j) { j["agents"][0]["role"] = role; });
    const auto m = DyadModel::load(s, "models/gaze-defaults.json");
    const NodeProbabilities p = m.nodeProbabilities("Gilbert");
    INFO(role);
    CHECK(p.accent > 0);
    CHECK(p.accent < 1);
    CHECK(m.tableOf("Gilbert").backChannelNod > 0);
  }
}
