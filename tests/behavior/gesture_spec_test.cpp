// The symbolic gesture specification (§4.2) and the data files it reads.
#include <catch2/catch.hpp>

#include "behavior/gesture_dictionary.h"
#include "behavior/gesture_limits.h"
#include "behavior/gesture_spec.h"
#include "core/error.h"
#include "core/json_document.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;
using animconv::test::SynTurn;
using animconv::test::SynWord;

namespace {
std::vector<GestureCall> callsFor(const std::vector<SynWord>& words) {
  static const GestureDictionary d = loadGestureDictionary("models/gestures.json");
  auto t = test::makeTimeline({SynTurn{"Gilbert", "George", {{words}}}});
  return specifyGestures(t.turns[0], d);
}

std::string failure(const std::string& text, const std::string& file) {
  try {
    auto doc = JsonDocument::parseText(text, file);
    if (file.find("limits") != std::string::npos) parseGestureLimits(doc->root());
    else parseGestureDictionary(doc->root());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the dictionary holds the paper's gestures") {
  const GestureDictionary d = loadGestureDictionary("models/gestures.json");
  CHECK(d.find("check")->type == "iconic");
  CHECK(d.find("account")->type == "metaphoric");
  CHECK(d.find("account")->hands == "both");
  CHECK(d.find("write")->type == "iconic");
  CHECK(d.find("make-out")->hands == "right");
  CHECK(d.find("withdraw")->trajectory.front().right->handshape == "jaw");
  CHECK(d.find("help")->trajectory.front().right->palm == "up");
  CHECK(d.find("bank")->type == "deictic");
  CHECK(d.beat.type == "beat");
  CHECK(d.find("blank") == nullptr);
}

TEST_CASE("every handshape the dictionary names is in models/handshapes.json") {
  const auto shapes = JsonDocument::parseFile("models/handshapes.json");
  const GestureDictionary d = loadGestureDictionary("models/gestures.json");
  auto known = [&](const std::string& s) { return shapes->json()["shapes"].contains(s); };
  std::vector<const GesturePrototype*> all{&d.beat};
  for (const auto& [name, g] : d.gestures) all.push_back(&g);
  for (const auto* g : all)
    for (const auto& k : g->trajectory) {
      if (k.left) CHECK(known(k.left->handshape));
      if (k.right) CHECK(known(k.right->handshape));
    }
  const GestureLimits l = loadGestureLimits("models/motion-limits.json");
  CHECK(known(l.restLeft.handshape));
  CHECK(l.handSpeed > 0);
}

TEST_CASE("types follow the semantic class: iconic, metaphoric, deictic") {
  CHECK(representationalType("concrete") == "iconic");
  CHECK(representationalType("abstract") == "metaphoric");
  CHECK(representationalType("spatializeable") == "deictic");
  CHECK(representationalType("none").empty());
  auto calls = callsFor({SynWord{"this", ""}, SynWord{"bank", "bank", "H*", "hearer-new", "spatializeable", "rheme", "bank1"}});
  REQUIRE(calls.size() == 1);
  CHECK(calls[0].type == "deictic");
  calls = callsFor({SynWord{"will", ""}, SynWord{"you", ""}, SynWord{"help", "help", "H*", "", "abstract"}, SynWord{"me", ""}});
  REQUIRE(calls.size() == 1);
  CHECK(calls[0].type == "metaphoric");
  CHECK(calls[0].conceptName == "help");
  calls = callsFor({SynWord{"you", ""}, SynWord{"can", ""}, SynWord{"write", "write", "H*", "", "concrete"}});
  REQUIRE(calls.size() == 1);
  CHECK(calls[0].type == "iconic");
}

TEST_CASE("beats where the content cannot be represented: 'I will WAIT for you'") {
  auto calls = callsFor({SynWord{"I", ""}, SynWord{"will", ""}, SynWord{"wait", "wait-for", "H*", "", "none"},
                         SynWord{"for", "wait-for"}, SynWord{"you", ""}});
  REQUIRE(calls.size() == 1);
  CHECK(calls[0].type == "beat");
  CHECK(calls[0].words == std::vector<int>{2});
  CHECK(calls[0].rule == "content that cannot be represented spatially");
}

TEST_CASE("old and unaccented thematic words call for nothing") {
  auto calls = callsFor({SynWord{"the", ""}, SynWord{"check", "check", "", "old", "concrete", "theme"},
                         SynWord{"is", ""}, SynWord{"here", "", "H*"}});
  CHECK(calls.empty());
}

TEST_CASE("at most one representational gesture per intonational phrase: the nucleus keeps it") {
  auto calls = callsFor({SynWord{"write", "write", "H*", "", "concrete"}, SynWord{"the", ""},
                         SynWord{"check", "check", "H*", "hearer-new", "concrete", "rheme", "c1"}});
  REQUIRE(calls.size() == 2);
  int representational = 0;
  for (const auto& c : calls) {
    if (c.type != "beat") {
      ++representational;
      CHECK(c.conceptName == "check");  // the nucleus
    } else {
      CHECK(c.conceptName == "write");
    }
  }
  CHECK(representational == 1);
}

TEST_CASE("a bad dictionary or limits file is a located error") {
  CHECK(failure(R"({"gestures": {"check": {"type": "iconic", "hands": "both", "trajectory": []}}, "beat": {}})",
                "gestures.json")
            .find("gestures.json:1:") != std::string::npos);
  const std::string badHeight = failure(
      R"({"gestures": {"x": {"type": "iconic", "hands": "right",
 "trajectory": [{"at": 0, "right": {"height": "knee"}}]}},
 "beat": {"type": "beat", "hands": "right", "trajectory": [{"at": 0, "right": {}}]}})",
      "gestures.json");
  CHECK(badHeight.find("gestures.json:2:") != std::string::npos);
  CHECK(badHeight.find("gestures.x.trajectory[0].right.height") != std::string::npos);
  const std::string badType = failure(
      R"({"gestures": {"x": {"type": "emblem", "hands": "right", "trajectory": [{"at": 0, "right": {}}]}}, "beat": {}})",
      "gestures.json");
  CHECK(badType.find("gestures.x.type") != std::string::npos);
  const std::string badFingers = failure(
      R"({"gestures": {}, "beat": {"type": "beat", "hands": "right", "trajectory": [{"at": 0, "right": {"fingers": "sideways"}}]}})",
      "gestures.json");
  CHECK(badFingers.find("beat.trajectory[0].right.fingers") != std::string::npos);
  const std::string badLimits = failure(R"({"handSpeed": -1})", "motion-limits.json");
  CHECK(badLimits.find("handSpeed") != std::string::npos);
}
