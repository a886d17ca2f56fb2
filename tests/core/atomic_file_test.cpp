#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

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

TEST_CASE("a missing input names the stage that makes it") {
  try {
    readJsonFile("/nonexistent/speech.json", "speak");
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(std::string(e.what()) == "/nonexistent/speech.json: no such file; run 'animconv speak' first");
  }
}
