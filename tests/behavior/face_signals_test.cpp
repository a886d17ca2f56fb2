// The facial expression generator (§4.6, §4.9): conversational signals on accents,
// punctuators on pauses, manipulator blinks, emblems from the scene; personality changes it.
#include <catch2/catch.hpp>

#include "behavior/face_signals.h"
#include "bank_scene.h"
#include "core/error.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;

namespace {

scene::Agent withParameter(const scene::Scene& s, const std::string& agent, const std::string& p, double v) {
  scene::Agent a = s.agent(agent);
  a.personality.set(p, v);
  return a;
}

int count(const std::vector<FacialAction>& v, const std::string& au, const std::string& group) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [&](const auto& a) { return a.au == au && a.group == group; }));
}

}  // namespace

TEST_CASE("a persuasive speaker raises the brows on every accent, another does not (§4.9)") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  const auto persuasive = conversationalSignals(tl, withParameter(s, "George", "browRaiseOnAccent", 1), 7);
  // George's accents: yes, blank, check. Each gets AU1 and AU2 spanning exactly the word.
  REQUIRE(count(persuasive, "AU1", "conversational-signal") == 3);
  REQUIRE(count(persuasive, "AU2", "conversational-signal") == 3);
  for (const auto& phrase : tl.turns[1].phrases)
    for (const auto& w : phrase.words) {
      if (!w.accent) continue;
      auto it = std::find_if(persuasive.begin(), persuasive.end(),
                             [&](const auto& a) { return a.au == "AU1" && a.start == w.start; });
      REQUIRE(it != persuasive.end());
      CHECK(it->end == Approx(w.end));
      CHECK(it->attackPeak > it->start);
      CHECK(it->relax <= it->end);
    }
  const auto flat = conversationalSignals(tl, withParameter(s, "George", "browRaiseOnAccent", 0), 7);
  CHECK(flat.empty());
}

TEST_CASE("the end of a question is marked by a brow raise (§2.1)") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  const auto f = conversationalSignals(tl, withParameter(s, "Gilbert", "browRaiseOnAccent", 0), 3);
  REQUIRE(count(f, "AU1", "conversational-signal") == 1);
  const auto& last = tl.turns[0].phrases.back().words.back();
  CHECK(f[0].start == last.start);
  CHECK(f[0].reason.find("end of question") != std::string::npos);
}

TEST_CASE("the speaker blinks on the pause after a statement and after a question (§2.1, §2.4)") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  const auto george = punctuators(tl, s.agent("George"), 1);
  REQUIRE(count(george, "AU45", "punctuator") == 2);       // after "yes" and after the answer
  const auto& pause = tl.pauses[1];                        // the phrase pause after "yes"
  REQUIRE(pause.kind == "phrase");
  CHECK(george[0].start == pause.start);                   // synchronized with the pause's start
  CHECK(george[0].end <= pause.end + 1e-9);
  const auto gilbert = punctuators(tl, s.agent("Gilbert"), 1);
  REQUIRE(count(gilbert, "AU45", "punctuator") == 1);
  CHECK(gilbert[0].start == tl.pauses[0].start);           // the turn pause after the question
}

TEST_CASE("a continuation pause brings a frown with probability frownOnPause") {
  const auto s = test::bankScene();
  const auto tl = test::makeTimeline(
      {{.speaker = "Gilbert",
        .addressee = "George",
        .phrases = {{{test::spelled("get", {"g", "eh", "t"}), test::spelled("check", {"ch", "eh", "k"}, true)}, "L-H%", 0.3},
                    {{test::spelled("then", {"dh", "eh", "n"}, true)}, "L-L%"}},
        .act = "propose",
        .mood = "command"}},
      0.2);
  const auto always = punctuators(tl, withParameter(s, "Gilbert", "frownOnPause", 1), 1);
  CHECK(count(always, "AU4", "punctuator") == 1);
  CHECK(count(always, "AU45", "punctuator") == 1);
  const auto never = punctuators(tl, withParameter(s, "Gilbert", "frownOnPause", 0), 1);
  CHECK(count(never, "AU4", "punctuator") == 0);
}

TEST_CASE("manipulator blinks follow blinkRate") {
  const auto s = test::bankScene();
  speech::Timeline tl;
  tl.duration = 120;
  const auto fast = manipulators(tl, withParameter(s, "George", "blinkRate", 30), {}, 5);
  CHECK(fast.size() >= 50);
  CHECK(fast.size() <= 70);
  for (const auto& b : fast) CHECK(b.group == "manipulator");
  CHECK(manipulators(tl, withParameter(s, "George", "blinkRate", 0), {}, 5).empty());
  // A punctuator blink has just wetted the eyes: no manipulator blink beside it.
  std::vector<FacialAction> punct;
  for (double t = 0; t < 120; t += 1.5) punct.push_back(blinkAt(t, t + 0.3, "punctuator", ""));
  CHECK(manipulators(tl, withParameter(s, "George", "blinkRate", 30), punct, 5).empty());
}

TEST_CASE("emblems are given by hand in the scene, at a word or at a time (§4.6)") {
  const auto s = test::bankScene([](nlohmann::json& j) {
    j["agents"][1]["emblems"] = {{{"au", "AU12"}, {"word", "YES"}, {"amount", 0.6}, {"meaning", "smile"}},
                                 {{"au", "AU15"}, {"at", 0.5}, {"duration", 0.4}}};
  });
  const auto tl = test::questionAndAnswer();
  const auto e = emblems(s, tl, s.agent("George"));
  REQUIRE(e.size() == 2);
  const auto& yes = tl.turns[1].phrases[0].words[0];
  CHECK(e[0].au == "AU12");
  CHECK(e[0].group == "emblem");
  CHECK(e[0].start == yes.start);
  CHECK(e[0].end == yes.end);
  CHECK(e[0].amount == 0.6);
  CHECK(e[1].start == 0.5);
  CHECK(e[1].end == Approx(0.9));
  CHECK(emblems(s, tl, s.agent("Gilbert")).empty());
}

TEST_CASE("a bad emblem is one located error") {
  const auto bad = test::bankScene([](nlohmann::json& j) { j["agents"][1]["emblems"] = {{{"au", "AU99"}, {"at", 1}}}; });
  try {
    emblems(bad, test::questionAndAnswer(), bad.agent("George"));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.loc().file == "test-scene.json");
    CHECK(e.loc().line > 0);
    CHECK(e.jsonPath() == "agents[1].emblems[0].au");
  }
  const auto missing = test::bankScene([](nlohmann::json& j) { j["agents"][1]["emblems"] = {{{"au", "AU12"}, {"word", "zebra"}}}; });
  CHECK_THROWS_WITH(emblems(missing, test::questionAndAnswer(), missing.agent("George")),
                    Catch::Contains("no word 'zebra' spoken by George"));
}

TEST_CASE("over 500 seeds brow raises follow browRaiseOnAccent") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  for (double p : {0.25, 0.6}) {
    const auto agent = withParameter(s, "George", "browRaiseOnAccent", p);
    int raised = 0, accents = 0;
    for (uint64_t seed = 1; seed <= 500; ++seed) {
      raised += count(conversationalSignals(tl, agent, seed), "AU1", "conversational-signal");
      accents += 3;
    }
    const double f = double(raised) / accents;
    INFO("p = " << p << ", frequency " << f);
    CHECK(std::abs(f - p) < 0.05);   // 1500 draws: 4 standard deviations
  }
}

TEST_CASE("the facial expression is the same for the same seed") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  const auto a = nlohmann::json(facialExpression(s, tl, s.agent("George")));
  const auto b = nlohmann::json(facialExpression(s, tl, s.agent("George")));
  CHECK(a == b);
}
