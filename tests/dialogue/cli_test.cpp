// `animconv plan` then `animconv say` write dialogue.json and utterances.json.
#include <catch2/catch.hpp>

#include "language/utterances.h"
#include "test_support.h"

using animconv::test::animconvBinary;
using animconv::test::runCommand;
using animconv::test::scratchDir;

TEST_CASE("animconv plan and say write both files for both worlds") {
  for (std::string name : {"bank", "train"}) {
    auto dir = scratchDir("dialogue-cli-" + name);
    std::string scene = "scenes/" + name + ".json";
    auto plan = runCommand(animconvBinary() + " plan " + scene + " --out " + dir.string() + " -q");
    INFO(plan.output);
    REQUIRE(plan.exitCode == 0);
    CHECK(std::filesystem::exists(dir / "dialogue.json"));
    auto say = runCommand(animconvBinary() + " say " + scene + " --out " + dir.string() + " -q");
    INFO(say.output);
    REQUIRE(say.exitCode == 0);
    auto u = animconv::language::readUtterances(dir / "utterances.json");
    CHECK(u.scene == name);
    CHECK(u.turns.size() >= 8);
  }
}

TEST_CASE("animconv say without a dialogue says which stage to run") {
  auto dir = scratchDir("dialogue-cli-missing");
  auto say = runCommand(animconvBinary() + " say scenes/bank.json --out " + dir.string() + " -q");
  CHECK(say.exitCode == 2);
  CHECK(say.output.find("animconv plan") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "utterances.json"));
}
