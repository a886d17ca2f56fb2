// Scenes of three and four agents: where they stand and face by default, whom each believes
// what about, and the stages that do not take a group yet refusing it with one located error.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace animconv;
using namespace animconv::scene;

namespace {

nlohmann::json bankJson() {
  std::ifstream in("scenes/bank.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

// The bank scene with `extra` more agents (Alice, Carol): with `defaultPlaces` every agent
// stands where the scene's defaults put it; otherwise Gilbert and George keep their places
// across the counter and Alice stands behind it, between them.
nlohmann::json bankGroup(size_t extra, bool defaultPlaces) {
  nlohmann::json j = bankJson();
  const char* names[] = {"Alice", "Carol"};
  for (size_t i = 0; i < extra; ++i) {
    j["agents"].push_back({{"name", names[i]}, {"role", "customer"}, {"voice", "kal_diphone"},
                           {"figure", {{"model", "jack-tall"}}}});
    j["world"]["agents"][names[i]] = {{"goals", nlohmann::json::array()}, {"beliefs", nlohmann::json::array()}};
  }
  if (defaultPlaces)
    for (auto& a : j["agents"]) a.erase("position");
  else if (extra > 0)
    j["agents"][2]["position"] = {0, 0, -1.1};
  return j;
}

double floorDistance(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[2] - b[2]); }

}  // namespace

TEST_CASE("two agents without positions stand where the bank scene puts them") {
  CHECK(arcPosition(0, 2) == Vec3{-0.6, 0, 0});
  CHECK(arcPosition(1, 2) == Vec3{0.6, 0, 0});
  Scene s = loadSceneText(bankGroup(0, true).dump(2), "bank-default-places.json");
  CHECK(s.agents[0].position == Vec3{-0.6, 0, 0});
  CHECK(s.agents[1].position == Vec3{0.6, 0, 0});
  // For two agents the group's centre is, as a direction, the other agent.
  CHECK(s.facingPoint("Gilbert") == s.agent("George").position);
  CHECK(s.other("Gilbert").name == "George");
}

TEST_CASE("three and four agents stand on an arc, neighbours 1.2 m apart, centred on the origin") {
  for (size_t extra : {1u, 2u}) {
    Scene s = loadSceneText(bankGroup(extra, true).dump(2), "bank-group.json");
    const size_t n = 2 + extra;
    INFO(n << " agents");
    REQUIRE(s.agents.size() == n);
    Vec3 centre{0, 0, 0};
    for (const auto& a : s.agents)
      for (int k = 0; k < 3; ++k) centre[k] += a.position[k] / double(n);
    CHECK(std::abs(centre[0]) < 1e-9);
    CHECK(std::abs(centre[2]) < 1e-9);
    for (size_t i = 0; i + 1 < n; ++i)
      CHECK(floorDistance(s.agents[i].position, s.agents[i + 1].position) == Approx(1.2));
    // Every pair stands apart; the first and last agents are the arc's ends, on the x axis' line.
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) CHECK(floorDistance(s.agents[i].position, s.agents[j].position) >= 1.0);
    CHECK(s.agents.front().position[2] == Approx(s.agents.back().position[2]));
    CHECK(s.agents.front().position[0] < 0);
    CHECK(s.agents.back().position[0] > 0);
  }
}

TEST_CASE("in a group each agent faces the group's centre, and 'the other' is refused") {
  Scene s = loadSceneText(bankGroup(1, false).dump(2), "bank-three.json");
  REQUIRE(s.agents.size() == 3);
  CHECK(s.agent("Gilbert").position == Vec3{-0.6, 0, 0});
  CHECK(s.agent("Alice").position == Vec3{0, 0, -1.1});
  const Vec3 f = s.facingPoint("Alice");
  const Vec3 g = s.agent("Gilbert").position, h = s.agent("George").position;
  for (int k = 0; k < 3; ++k) CHECK(f[k] == Approx((g[k] + h[k]) / 2).margin(1e-12));
  CHECK(s.others("Alice").size() == 2);
  CHECK(s.others("Alice")[0]->name == "Gilbert");
  CHECK_THROWS_AS(s.other("Alice"), Error);
}

TEST_CASE("beliefsAbout is kept per other agent") {
  nlohmann::json j = bankGroup(1, false);
  j["world"]["agents"]["Gilbert"]["beliefsAbout"] = {{"George", nlohmann::json::array()},
                                                     {"Alice", nlohmann::json::array({nlohmann::json::array({"teller", "Gilbert"})})}};
  Scene s = loadSceneText(j.dump(2), "bank-three.json");
  const Mind& gilbert = s.world.mind("Gilbert");
  REQUIRE(gilbert.beliefsAbout.size() == 2);
  CHECK(gilbert.beliefsAbout.at("George").empty());
  CHECK(gilbert.beliefsAbout.at("Alice") == std::vector<Atom>{{"teller", "Gilbert"}});
}

TEST_CASE("check and plan take a three-agent scene") {
  const fs::path dir = test::scratchDir("group-scene");
  const fs::path scene = dir / "bank-three.json";
  std::ofstream(scene) << bankGroup(1, false).dump(2);
  auto check = test::runCommand(test::animconvBinary() + " check " + scene.string());
  INFO(check.output);
  CHECK(check.exitCode == 0);
  CHECK(check.output.find("with agents Gilbert, George and Alice") != std::string::npos);

  const fs::path planned = dir / "planned";
  auto plan = test::runCommand(test::animconvBinary() + " plan " + scene.string() + " --quiet --out " + planned.string());
  INFO(plan.output);
  CHECK(plan.exitCode == 0);
  CHECK(fs::exists(planned / "dialogue.json"));
}
