// Every malformed scene in tests/data/bad-scenes/ gets its one located message from
// `animconv check` and exit code 2, and a stage run on it writes nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {
std::vector<fs::path> badScenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator("tests/data/bad-scenes"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string firstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}
}  // namespace

TEST_CASE("at least ten malformed scenes, each with its expected message") {
  auto scenes = badScenes();
  REQUIRE(scenes.size() >= 10);
  for (const auto& scene : scenes) {
    fs::path expectedFile = fs::path(scene).replace_extension(".expected");
    INFO(scene.string());
    REQUIRE(fs::exists(expectedFile));
    const std::string expected = "animconv: " + firstLine(expectedFile);
    auto r = test::runCommand(test::animconvBinary() + " check " + scene.string());
    CHECK(r.exitCode == 2);
    // One message, one line, starting with the expected text.
    CHECK(r.output.rfind(expected, 0) == 0);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
}

// What check finds beyond the scene file (a voice, a figure model, the figures' and props'
// places, emblems, gaze tables), run finds before its first stage: the same line, exit 2, and
// no run folder.
TEST_CASE("run on each malformed scene stops before its first stage with check's message") {
  const fs::path base = test::scratchDir("bad-scene-run-all");
  for (const auto& scene : badScenes()) {
    INFO(scene.string());
    const fs::path out = base / scene.stem();
    auto r = test::runCommand(test::animconvBinary() + " run " + scene.string() + " --quiet --out " + out.string());
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK(r.output.rfind("animconv: " + firstLine(fs::path(scene).replace_extension(".expected")), 0) == 0);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("a stage run on a malformed scene writes nothing") {
  fs::path out = test::scratchDir("bad-scene-run") / "out";
  for (const char* stage : {"plan", "run"}) {
    auto r = test::runCommand(test::animconvBinary() + " " + stage +
                              " tests/data/bad-scenes/voice-not-string.json --out " + out.string());
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_FALSE(fs::exists(out));
  }
}
