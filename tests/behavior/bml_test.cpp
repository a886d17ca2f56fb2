// BML 1.0 blocks (one per turn) from the gesture score.
#include <catch2/catch.hpp>

#include <fstream>

#include <fmt/format.h>

#include "behavior/behave.h"
#include "behavior/bml.h"
#include "core/atomic_file.h"
#include "scene/scene.h"
#include "synthetic_speech.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::behavior;

TEST_CASE("one BML block per turn, characterId the speaker, speech with word syncs, gestures in block time") {
  const auto timeline = test::makeTimeline(test::bankDialogue());
  const auto scene = scene::loadScene("scenes/bank.json");
  const Score score = behave(scene, timeline, {});
  const auto blocks = bmlBlocks(score, timeline);
  auto block = [&](const std::string& id) {
    for (const auto& b : blocks)
      if (b.id == id) return formatBml(b);
    FAIL("no BML block " << id);
    return std::string();
  };
  const std::string xml = block("turn-00");
  CHECK(xml.find("<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\"") != std::string::npos);
  CHECK(xml.find("id=\"turn-00\" characterId=\"Gilbert\"") != std::string::npos);
  CHECK(xml.find("<text><sync id=\"w0\"/>Do <sync id=\"w1\"/>you") != std::string::npos);
  CHECK(xml.find("<sync id=\"w6\"/></text>") != std::string::npos);  // after the last of 6 words
  CHECK(block("turn-01").find("characterId=\"George\"") != std::string::npos);
  // The iconic of "check" with its sync points in seconds from the block's start.
  const Gesture* check = nullptr;
  for (const auto& g : score.agent("Gilbert").gestures)
    if (g.conceptName == "check" && g.words.front().turn == 0) check = &g;
  REQUIRE(check);
  CHECK(xml.find("<gesture id=\"" + check->id + "\" lexeme=\"check\" mode=\"BOTH_HANDS\" start=\"" +
                 bmlTime(check->phases.start - timeline.turns[0].start) + "\"") != std::string::npos);
  CHECK(xml.find("stroke=\"" + bmlTime(check->phases.stroke - timeline.turns[0].start) + "\"") != std::string::npos);
  CHECK(xml.find("lexeme=\"BEAT\"") != std::string::npos);
  CHECK(xml.find("animconv:superimposedOn=\"" + check->id + "\"") != std::string::npos);
  // Block 6 (Gilbert's proposal) times are relative to its own start, not the conversation's.
  const std::string xml6 = block("turn-06");
  CHECK(xml6.find("lexeme=\"withdraw\"") != std::string::npos);
  CHECK(xml6.find("animconv:coarticulated=\"true\"") != std::string::npos);
}

TEST_CASE("BML files are well-formed XML and escape text") {
  auto turns = test::bankDialogue();
  turns[0].phrases[0].words[0].text = "Do<&>";
  const auto timeline = test::makeTimeline(turns);
  const Score score = behave(scene::loadScene("scenes/bank.json"), timeline, {});
  const auto dir = test::scratchDir("behavior-bml");
  std::filesystem::create_directories(dir / "bml");
  writeFileAtomic(dir / "bml" / "turn-99.xml", "stale");
  writeBml(dir / "bml", score, timeline);
  CHECK_FALSE(std::filesystem::exists(dir / "bml" / "turn-99.xml"));
  for (size_t i = 0; i < timeline.turns.size(); ++i) {
    const auto file = dir / "bml" / fmt::format("turn-{:02}.xml", i);
    REQUIRE(std::filesystem::exists(file));
    auto r = test::runCommand("xmllint --noout " + file.string());
    INFO(r.output);
    CHECK(r.exitCode == 0);
  }
  CHECK(readFile(dir / "bml" / "turn-00.xml").find("Do&lt;&amp;&gt;") != std::string::npos);
}
