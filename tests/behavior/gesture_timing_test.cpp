// Foreshortening and aborting (§4.4) forced with hand-made timelines: a stroke too soon after
// the turn's start for a full preparation, and one too soon for any preparation at all.
#include <catch2/catch.hpp>

#include "behavior/gesture_generator.h"
#include "scene/scene.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;
using animconv::test::SynTurn;
using animconv::test::SynWord;

namespace {

// Gilbert's turn opens with the accented concept word; `lead` seconds of speech come first.
speech::Timeline openingStroke(const std::string& conceptName, const std::string& cls, double lead,
                               double wordDuration = 0.3) {
  std::vector<SynWord> words;
  if (lead > 0) words.push_back(SynWord{"so", "", "", "", "none", "rheme", "", lead});
  words.push_back(SynWord{conceptName, conceptName, "H*", "hearer-new", cls, "rheme", "", wordDuration});
  words.push_back(SynWord{"now", ""});
  SynTurn george{"George", "Gilbert", {{{SynWord{"Well", ""}, SynWord{"yes", ""}}}}};
  SynTurn gilbert{"Gilbert", "George", {{words}}};
  gilbert.gapBefore = 0.05;
  return test::makeTimeline({george, gilbert});
}

GestureResult run(const speech::Timeline& t) {
  return generateGestures(scene::loadScene("scenes/bank.json"), t, loadGestureDictionary("models/gestures.json"),
                          loadGestureLimits("models/motion-limits.json"));
}

}  // namespace

TEST_CASE("a gesture with time for its preparation is not foreshortened") {
  auto r = run(openingStroke("check", "concrete", 0.9));
  REQUIRE(r.gestures["Gilbert"].size() == 1);
  const Gesture& g = r.gestures["Gilbert"][0];
  CHECK_FALSE(g.foreshortened);
  CHECK_FALSE(g.aborted);
  CHECK(g.reason.empty());
}

TEST_CASE("a stroke soon after the turn begins is foreshortened") {
  // The account box's first pose is ~0.6 m from rest: 0.4 s at 1.5 m/s, a full preparation 0.45 s.
  auto t = openingStroke("account", "abstract", 0.4);
  auto r = run(t);
  REQUIRE(r.gestures["Gilbert"].size() == 1);
  const Gesture& g = r.gestures["Gilbert"][0];
  INFO(g.reason);
  CHECK(g.type == "metaphoric");
  CHECK(g.foreshortened);
  CHECK_FALSE(g.aborted);
  CHECK(g.reason.find("foreshortened") != std::string::npos);
  CHECK(g.phases.start >= t.turns[1].start - 1e-9);  // not before George has finished
  CHECK(g.phases.ready - g.phases.start < 0.45);
  // Made smaller: some pose moved toward rest from the dictionary's.
  const auto dictionary = loadGestureDictionary("models/gestures.json");
  const auto& proto = dictionary.gestures.at("account");
  CHECK(nlohmann::json(g.trajectory).dump() != nlohmann::json(proto.trajectory).dump());
}

TEST_CASE("a stroke at the very start of the turn is aborted") {
  auto t = openingStroke("check", "concrete", 0.0, 0.2);
  auto r = run(t);
  REQUIRE(r.gestures["Gilbert"].size() == 1);
  const Gesture& g = r.gestures["Gilbert"][0];
  INFO(g.reason);
  CHECK(g.aborted);
  CHECK(g.reason.find("aborted") != std::string::npos);
}

TEST_CASE("a relaxation cut short by the next speaker is foreshortened and ends before he speaks") {
  // Gilbert's stroke on his last word; George answers 0.1 s later.
  SynTurn gilbert{"Gilbert", "George",
                  {{{SynWord{"Do", ""}, SynWord{"you", ""}, SynWord{"have", "have"}, SynWord{"a", ""},
                     SynWord{"check", "check", "H*", "hearer-new", "concrete", "rheme", "check1", 0.35}},
                    "H-H%"}}};
  SynTurn george{"George", "Gilbert", {{{SynWord{"Yes", "", "H*"}}}}};
  george.gapBefore = 0.1;
  auto t = test::makeTimeline({gilbert, george});
  auto r = run(t);
  REQUIRE(r.gestures["Gilbert"].size() == 1);
  const Gesture& g = r.gestures["Gilbert"][0];
  INFO(g.reason);
  CHECK(g.foreshortened);
  CHECK(g.phases.end <= t.turns[1].start + 1e-9);
  CHECK(g.phases.end - g.phases.relax < 0.5);
}

TEST_CASE("gestures far apart in one utterance relax between them") {
  std::vector<SynWord> words{SynWord{"so", "", "", "", "none", "rheme", "", 0.9},
                             SynWord{"check", "check", "H*", "hearer-new", "concrete", "rheme", "check1", 0.35}};
  for (int i = 0; i < 18; ++i) words.push_back(SynWord{"la", ""});  // longer than timing.maxHold
  SynTurn gilbert{"Gilbert", "George",
                  {{words, "L-H%", 0.3},
                   {{SynWord{"and", ""}, SynWord{"account", "account", "H*", "hearer-new", "abstract", "rheme", "a1", 0.4}}}}};
  auto t = test::makeTimeline({gilbert});
  auto r = run(t);
  REQUIRE(r.gestures["Gilbert"].size() == 2);
  const Gesture& first = r.gestures["Gilbert"][0];
  const Gesture& second = r.gestures["Gilbert"][1];
  CHECK_FALSE(first.coarticulated);
  CHECK(first.phases.end > first.phases.relax);
  CHECK(second.phases.start >= first.phases.end - 1e-9);
  CHECK(patnet::formatTrace(r.trace).find("a long pause before the next: rest between them") != std::string::npos);
}
