#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "scene/scene.h"

using namespace animconv;
using namespace animconv::scene;

TEST_CASE("the bank scene loads with its two agents") {
  Scene s = loadScene("scenes/bank.json");
  REQUIRE(s.name == "bank");
  REQUIRE(s.agents.size() == 2);
  REQUIRE(s.agent("Gilbert").voice == "kal_diphone");
  REQUIRE(s.agent("George").voice == "ked_diphone");
  REQUIRE(s.other("Gilbert").name == "George");
  REQUIRE(s.other("George").name == "Gilbert");
  REQUIRE(s.agent("Gilbert").figure.model != s.agent("George").figure.model);
  REQUIRE(s.render.width == 1280);
  REQUIRE(s.render.height == 720);
  REQUIRE(s.render.fps == 30);
}

TEST_CASE("the bank world holds facts and goals, not sentences") {
  Scene s = loadScene("scenes/bank.json");
  REQUIRE_FALSE(s.world.entities.empty());
  REQUIRE_FALSE(s.world.actions.empty());
  REQUIRE(s.world.minds.size() == 2);
  REQUIRE(s.world.lexicon.at("check").semanticClass == SemanticClass::Concrete);
  REQUIRE(s.world.lexicon.at("account").semanticClass == SemanticClass::Abstract);
  // No line of the dialogue is stored in the scene: the planner must produce them.
  std::string text = s.document->json().dump();
  for (const char* line : {"Do you have a blank check", "Yes, I have", "made out to you for fifty"})
    REQUIRE(text.find(line) == std::string::npos);
}

TEST_CASE("personality parameters fall back to documented defaults") {
  Scene s = loadScene("scenes/bank.json");
  const auto& p = s.agent("Gilbert").personality;
  for (const auto& param : personalityParameters()) {
    double v = p.get(param.name);
    REQUIRE(v >= param.min);
    REQUIRE(v <= param.max);
  }
  Personality empty;
  REQUIRE(empty.get("blinkRate") == personalityParameters()[1].defaultValue);
  REQUIRE_THROWS_AS(empty.get("charisma"), Error);
}

TEST_CASE("an unknown agent is an error") {
  Scene s = loadScene("scenes/bank.json");
  REQUIRE(s.findAgent("Nobody") == nullptr);
  REQUIRE_THROWS_AS(s.agent("Nobody"), Error);
}

TEST_CASE("a missing scene file is an input error") {
  REQUIRE_THROWS_AS(loadScene("scenes/no-such-scene.json"), InputError);
}

TEST_CASE("every personality parameter is documented in scenes/README.md") {
  std::ifstream in("scenes/README.md");
  std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& p : personalityParameters()) {
    INFO(p.name);
    CHECK(doc.find(std::string("| `") + p.name + "` |") != std::string::npos);
  }
}
