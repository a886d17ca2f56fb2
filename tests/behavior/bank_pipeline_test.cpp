// The bank dialogue through the real upstream stages: plan, say, speak (Festival), then
// behave. The paper's gestures (§2.1, §4.4) must come out of the rules on that speech.
#include <catch2/catch.hpp>

#include <algorithm>

#include "behavior/score.h"
#include "speech/timeline.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::behavior;

namespace {

struct BankRun {
  speech::Timeline timeline;
  Score score;
  std::string trace;
};

// Runs the four stages once for every test case in this file.
const BankRun& bankRun() {
  static const BankRun run = [] {
    const auto dir = test::scratchDir("behavior-bank");
    for (const char* stage : {"plan", "say", "speak", "behave"}) {
      const auto r = test::runCommand(test::animconvBinary() + " " + stage + " scenes/bank.json --quiet --trace --out " +
                                      dir.string());
      if (r.exitCode != 0) FAIL("animconv " << stage << " failed: " << r.output);
    }
    return BankRun{speech::readTimeline(dir / "speech.json"), readScore(dir / "score.json"),
                   test::runCommand("cat " + (dir / "trace" / "gestures.tsv").string()).output};
  }();
  return run;
}

const Gesture* find(const std::vector<Gesture>& list, int turn, const std::string& conceptName) {
  for (const auto& g : list)
    if (!g.words.empty() && g.words.front().turn == turn && g.conceptName == conceptName) return &g;
  return nullptr;
}

// The vowel of the accented syllable among the gesture's words (or the phrase's nuclear stress).
std::optional<double> accentedVowel(const speech::Timeline& t, const Gesture& g) {
  const auto& phrase = t.turns[g.words.front().turn].phrases[g.words.front().phrase];
  for (const auto& w : g.words) {
    const auto& word = phrase.words[w.word];
    if (w.word == phrase.nucleus && phrase.nuclearStress) return *phrase.nuclearStress;
    if (word.accent && word.stressedSyllable >= 0) return word.syllables[word.stressedSyllable].vowelStart;
  }
  // Unaccented words: the stroke is set to the phrase's nuclear stress (§4.2).
  return phrase.nuclearStress;
}

}  // namespace

TEST_CASE("bank: Gilbert's first question has an iconic stroke on 'check' and a beat on 'blank' over it") {
  const auto& run = bankRun();
  REQUIRE(run.timeline.turns.size() >= 7);
  // The question is the first turn Gilbert speaks (George opens by asking for help).
  int question = -1;
  for (const auto& t : run.timeline.turns)
    if (t.speaker == "Gilbert" && question < 0) question = t.index;
  REQUIRE(question >= 0);
  REQUIRE(run.timeline.turns[question].text == "Do you have a blank check?");
  const auto& gilbert = run.score.agent("Gilbert").gestures;
  const Gesture* check = find(gilbert, question, "check");
  REQUIRE(check);
  CHECK(check->type == "iconic");
  CHECK_FALSE(check->aborted);
  const Gesture* blank = find(gilbert, question, "blank");
  REQUIRE(blank);
  CHECK(blank->type == "beat");
  REQUIRE(blank->superimposedOn);
  CHECK(*blank->superimposedOn == check->id);
}

TEST_CASE("bank: a metaphoric on 'account'") {
  const auto& run = bankRun();
  const Gesture* account = nullptr;
  for (const auto& g : run.score.agent("Gilbert").gestures)
    if (g.conceptName == "account" && g.type == "metaphoric") account = &g;
  REQUIRE(account);
  CHECK_FALSE(account->aborted);
}

TEST_CASE("bank: 'made out to you' co-articulates into 'withdraw'") {
  const auto& run = bankRun();
  const Gesture* made = nullptr;
  const Gesture* withdraw = nullptr;
  for (const auto& g : run.score.agent("Gilbert").gestures) {
    if (g.conceptName == "make-out" && !g.aborted) made = &g;
    if (g.conceptName == "withdraw" && !g.aborted) withdraw = &g;
  }
  REQUIRE(made);
  REQUIRE(withdraw);
  CHECK(made->words.front().turn == withdraw->words.front().turn);
  CHECK(made->coarticulated);
  CHECK(made->phases.end == Approx(withdraw->phases.start));
  CHECK(withdraw->phases.end > withdraw->phases.relax);
  CHECK(run.trace.find("parse-net: co-articulate") != std::string::npos);
}

TEST_CASE("bank: each representational stroke is within 100 ms before or at its accented vowel") {
  const auto& run = bankRun();
  int checked = 0;
  for (const auto& a : run.score.agents)
    for (const auto& g : a.gestures) {
      if (g.type == "beat" || g.aborted) continue;
      auto vowel = accentedVowel(run.timeline, g);
      INFO(g.id << " " << g.conceptName << " stroke " << g.phases.stroke);
      REQUIRE(vowel);
      CHECK(g.phases.stroke <= *vowel + 1e-9);
      CHECK(g.phases.stroke >= *vowel - 0.1);
      ++checked;
    }
  CHECK(checked >= 4);
}

TEST_CASE("bank: no gesture by a listener, hands at rest between turns") {
  const auto& run = bankRun();
  for (const auto& a : run.score.agents)
    for (const auto& g : a.gestures) {
      const auto& turn = run.timeline.turns[g.words.front().turn];
      INFO(a.agent << " " << g.id << " " << g.conceptName << " turn " << turn.index);
      CHECK(turn.speaker == a.agent);
      CHECK(g.phases.start >= turn.start - 1e-9);
      if (turn.index + 1 < static_cast<int>(run.timeline.turns.size()))
        CHECK(g.phases.end <= run.timeline.turns[turn.index + 1].start + 1e-9);
    }
}
