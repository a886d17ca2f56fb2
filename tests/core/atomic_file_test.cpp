#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "test_support.h"

using namespace animconv;
namespace fs = std::filesystem;

TEST_CASE("an atomic write appears whole under its name and leaves no temporary") {
  fs::path dir = test::scratchDir("core-atomic");
  writeJsonAtomic(dir / "sub" / "a.json", Json{{"x", 1}});
  REQUIRE(readJsonFile(dir / "sub" / "a.json")["x"] == 1);
  REQUIRE(std::distance(fs::directory_iterator(dir / "sub"), fs::directory_iterator()) == 1);
}

TEST_CASE("an uncommitted file never reaches its target") {
  fs::path dir = test::scratchDir("core-atomic-abort");
  {
    AtomicFile f(dir / "b.txt");
    std::ofstream(f.tempPath()) << "half";
  }
  REQUIRE_FALSE(fs::exists(dir / "b.txt"));
  REQUIRE(fs::is_empty(dir));
}

TEST_CASE("a killed writer's temporaries of one target are removed, nobody else's") {
  fs::path dir = test::scratchDir("core-atomic-stale");
  for (const char* name : {".a.plate.tmp-node1-41", ".a.plate.tmp-node2-7", ".ab.plate.tmp-node1-41",
                           ".b.plate.tmp-node1-41", "a.plate"})
    std::ofstream(dir / name) << "x";
  removeStaleTemporaries(dir / "a.plate");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{".ab.plate.tmp-node1-41", ".b.plate.tmp-node1-41", "a.plate"});
  removeStaleTemporaries(dir / "missing" / "c.plate");  // no folder: nothing to do
}

TEST_CASE("a missing input names the stage that makes it") {
  try {
    readJsonFile("/nonexistent/speech.json", "speak");
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(std::string(e.what()) == "/nonexistent/speech.json: no such file; run 'animconv speak' first");
  }
}
