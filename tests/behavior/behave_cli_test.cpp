// `animconv behave`: reads speech.json from the run folder, writes score.json, bml/ and, with
// --trace, trace/gestures.tsv; a missing or malformed speech.json is bad input.
#include <catch2/catch.hpp>

#include "behavior/score.h"
#include "core/atomic_file.h"
#include "synthetic_speech.h"
#include "test_support.h"

using namespace animconv;

TEST_CASE("animconv behave writes the gesture score, the BML blocks and the trace") {
  const auto dir = test::scratchDir("behave-cli");
  speech::writeTimeline(dir / "speech.json", test::asSpeakWritesIt(test::makeTimeline(test::bankDialogue())));
  auto r = test::runCommand(test::animconvBinary() + " behave scenes/bank.json --quiet --trace --out " + dir.string());
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const behavior::Score score = behavior::readScore(dir / "score.json");
  CHECK(score.scene == "bank");
  CHECK_FALSE(score.agent("Gilbert").gestures.empty());
  CHECK(std::filesystem::exists(dir / "bml" / "turn-00.xml"));
  CHECK(std::filesystem::exists(dir / "bml" / "turn-07.xml"));
  const std::string trace = readFile(dir / "trace" / "gestures.tsv");
  CHECK(trace.find("parse-net:George") != std::string::npos);
  // The same input gives the same bytes.
  const std::string first = readFile(dir / "score.json");
  r = test::runCommand(test::animconvBinary() + " behave scenes/bank.json --quiet --out " + dir.string());
  REQUIRE(r.exitCode == 0);
  CHECK(readFile(dir / "score.json") == first);
}

TEST_CASE("animconv behave without speech.json says which stage makes it") {
  const auto dir = test::scratchDir("behave-cli-missing");
  auto r = test::runCommand(test::animconvBinary() + " behave scenes/bank.json --quiet --out " + dir.string());
  CHECK(r.exitCode == 2);
  CHECK(r.output.find("speech.json") != std::string::npos);
  CHECK(r.output.find("speak") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "score.json"));
}

TEST_CASE("animconv behave on a speech.json naming an unknown speaker fails cleanly") {
  const auto dir = test::scratchDir("behave-cli-bad");
  auto t = test::asSpeakWritesIt(test::makeTimeline(test::bankDialogue()));
  t.turns[1].speaker = "Gandalf";
  speech::writeTimeline(dir / "speech.json", t);
  auto r = test::runCommand(test::animconvBinary() + " behave scenes/bank.json --quiet --out " + dir.string());
  CHECK(r.exitCode == 2);
  CHECK(r.output.find("Gandalf") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "score.json"));
  CHECK_FALSE(std::filesystem::exists(dir / "bml"));
}
