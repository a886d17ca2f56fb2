#include <catch2/catch.hpp>

#include <filesystem>

#include "test_support.h"

using namespace animconv;

namespace {
test::CommandResult runAnimconv(const std::string& args) {
  return test::runCommand(test::animconvBinary() + " " + args);
}
}  // namespace

TEST_CASE("the help lists every subcommand") {
  auto r = runAnimconv("--help");
  REQUIRE(r.exitCode == 0);
  for (const char* cmd : {"run", "plan", "say", "speak", "behave", "animate", "render", "mux", "check"})
    CHECK(r.output.find(std::string("\n  ") + cmd + " ") != std::string::npos);
}

TEST_CASE("every subcommand has its own help") {
  for (const char* cmd : {"run", "plan", "say", "speak", "behave", "animate", "render", "mux", "check"}) {
    auto r = runAnimconv(std::string(cmd) + " --help");
    INFO(cmd);
    CHECK(r.exitCode == 0);
    CHECK(r.output.find("scene") != std::string::npos);
  }
}

TEST_CASE("the version flag prints the version") {
  auto r = runAnimconv("--version");
  REQUIRE(r.exitCode == 0);
  REQUIRE(r.output.rfind("animconv ", 0) == 0);
}

TEST_CASE("check accepts the bank scene") {
  auto r = runAnimconv("check scenes/bank.json");
  REQUIRE(r.exitCode == 0);
  REQUIRE(r.output.find("valid scene 'bank'") != std::string::npos);
}

TEST_CASE("a missing scene, an unknown option and a bad option value exit 2") {
  CHECK(runAnimconv("check scenes/nope.json").exitCode == 2);
  CHECK(runAnimconv("render scenes/bank.json --bogus").exitCode == 2);
  auto r = runAnimconv("render scenes/bank.json --resolution 12by7 --out /tmp/animconv-cli-bad-res");
  CHECK(r.exitCode == 2);
  CHECK(r.output.find("--resolution: expected WIDTHxHEIGHT") != std::string::npos);
  CHECK(runAnimconv("").exitCode == 2);
}

TEST_CASE("animconv starts without OpenImageIO, whose module lies beside it for the commands that need it") {
  // The dynamic loader's list of what it loads (ld.so(8), LD_DEBUG): OpenImageIO's 260
  // libraries took 0.36 s of every start (core/image_files.h).
  auto r = test::runCommand("LD_DEBUG=files " + test::animconvBinary() + " check scenes/bank.json");
  REQUIRE(r.exitCode == 0);
  CHECK(r.output.find("libembree3") != std::string::npos);  // the list is there
  CHECK(r.output.find("libOpenImageIO") == std::string::npos);
  const std::filesystem::path module = std::filesystem::path(test::animconvBinary()).parent_path() / "animconv-oiio.so";
  CHECK(std::filesystem::exists(module));
}
