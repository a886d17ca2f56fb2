// The gesture PaT-Nets (§4.4) on the bank dialogue (§2.1), from a hand-made timeline with
// the say stage's annotations, and on timelines made to force a foreshortening and an abort.
#include <catch2/catch.hpp>

#include <algorithm>

#include "behavior/gesture_generator.h"
#include "scene/scene.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;
using animconv::test::findWord;
using animconv::test::makeTimeline;

namespace {

struct Run {
  scene::Scene scene = scene::loadScene("scenes/bank.json");
  GestureDictionary dictionary = loadGestureDictionary("models/gestures.json");
  GestureLimits limits = loadGestureLimits("models/motion-limits.json");
  speech::Timeline timeline;
  GestureResult result;
  explicit Run(speech::Timeline t) : timeline(std::move(t)) {
    result = generateGestures(scene, timeline, dictionary, limits);
  }
  const std::vector<Gesture>& of(const std::string& agent) { return result.gestures[agent]; }
};

bool hasWord(const Gesture& g, int turn, const std::string& text) {
  return std::any_of(g.words.begin(), g.words.end(), [&](const WordRef& w) { return w.turn == turn && w.text == text; });
}

const Gesture* gestureOn(const std::vector<Gesture>& list, int turn, const std::string& text) {
  for (const auto& g : list)
    if (hasWord(g, turn, text)) return &g;
  return nullptr;
}

double vowelOf(const speech::Timeline& t, int turn, const std::string& text) {
  const speech::Word& w = *findWord(t, turn, text).w;
  return w.syllables[w.stressedSyllable].vowelStart;
}

}  // namespace

TEST_CASE("'Do you have a blank CHECK?': an iconic stroke on 'check' with a beat on 'blank' superimposed") {
  Run run(makeTimeline(test::bankDialogue()));
  const Gesture* check = gestureOn(run.of("Gilbert"), 0, "check");
  REQUIRE(check);
  CHECK(check->type == "iconic");
  CHECK(check->conceptName == "check");
  CHECK(check->hands == "both");
  CHECK_FALSE(check->aborted);
  CHECK(check->trajectory.size() == 4);  // the rectangle's corners
  CHECK(check->trajectory.front().right->handshape == "sketch");
  const Gesture* blank = gestureOn(run.of("Gilbert"), 0, "blank");
  REQUIRE(blank);
  CHECK(blank->type == "beat");
  REQUIRE(blank->superimposedOn);
  CHECK(*blank->superimposedOn == check->id);
  // The beat falls on the stressed syllable of "blank", inside the iconic gesture.
  CHECK(blank->phases.stroke == Approx(vowelOf(run.timeline, 0, "blank")).margin(1e-9));
  CHECK(blank->phases.start >= check->phases.start);
  CHECK(blank->phases.end <= check->phases.end + 1e-9);
  // Preparation at or before the phrase's start; relaxation after the stroke, before George speaks.
  const auto& phrase = run.timeline.turns[0].phrases[0];
  CHECK(check->phases.start <= phrase.start + 1e-9);
  CHECK(check->phases.ready <= *phrase.nuclearStress);
  CHECK(check->phases.relax >= check->phases.strokeEnd - 1e-9);
  CHECK(check->phases.end <= run.timeline.turns[1].start + 1e-9);
}

TEST_CASE("'Do you have an ACCOUNT for the check?': a metaphoric box with both hands") {
  Run run(makeTimeline(test::bankDialogue()));
  const Gesture* account = gestureOn(run.of("Gilbert"), 2, "account");
  REQUIRE(account);
  CHECK(account->type == "metaphoric");
  CHECK(account->hands == "both");
  CHECK(account->trajectory.front().left->palm == "in");
  CHECK_FALSE(account->aborted);
  // The old "check" of the same question gets no gesture.
  CHECK_FALSE(gestureOn(run.of("Gilbert"), 2, "check"));
}

TEST_CASE("'made OUT to you' co-articulates into 'WITHDRAW' without relaxing, the last one relaxes") {
  Run run(makeTimeline(test::bankDialogue()));
  const Gesture* made = gestureOn(run.of("Gilbert"), 6, "out");
  const Gesture* withdraw = gestureOn(run.of("Gilbert"), 6, "withdraw");
  REQUIRE(made);
  REQUIRE(withdraw);
  CHECK(made->type == "iconic");
  CHECK(made->conceptName == "make-out");
  CHECK(hasWord(*made, 6, "made"));  // the unaccented "made" goes with it
  CHECK(made->hands == "right");
  CHECK(made->trajectory.front().right->handshape == "pen");
  CHECK(withdraw->type == "metaphoric");
  CHECK(withdraw->trajectory.back().right->handshape == "jaw");
  CHECK(withdraw->trajectory.back().right->distance == "close");  // pulled toward the chest
  CHECK(made->coarticulated);
  CHECK(made->reason.find("withdraw") != std::string::npos);
  // Its relaxation and withdraw's preparation are one: it ends where withdraw begins.
  CHECK(made->phases.end == Approx(withdraw->phases.start));
  CHECK(made->phases.relax == Approx(made->phases.end));
  CHECK_FALSE(withdraw->coarticulated);
  CHECK(withdraw->phases.end > withdraw->phases.relax);  // the top of the stack relaxes
  CHECK(withdraw->phases.end <= run.timeline.turns[7].start + 1e-9);
}

TEST_CASE("every representational stroke is within 100 ms before or at its accented vowel") {
  Run run(makeTimeline(test::bankDialogue()));
  int checked = 0;
  for (const auto& [agent, list] : run.result.gestures)
    for (const auto& g : list) {
      if (g.type == "beat" || g.aborted) continue;
      const auto& phrase = run.timeline.turns[g.words.front().turn].phrases[g.words.front().phrase];
      double vowel = -1;
      for (const auto& w : g.words) {
        const auto& word = phrase.words[w.word];
        if (word.accent) vowel = word.syllables[word.stressedSyllable].vowelStart;
      }
      REQUIRE(vowel >= 0);
      INFO(g.id << " " << g.conceptName << " stroke " << g.phases.stroke << " vowel " << vowel);
      CHECK(g.phases.stroke <= vowel + 1e-9);
      CHECK(g.phases.stroke >= vowel - 0.1);
      CHECK(g.phases.strokeStart <= g.phases.stroke);
      CHECK(g.phases.stroke <= g.phases.strokeEnd);
      ++checked;
    }
  CHECK(checked >= 4);  // check, account, made out, withdraw
}

TEST_CASE("a listener never gestures and the hands are at rest between turns") {
  Run run(makeTimeline(test::bankDialogue()));
  int gestures = 0;
  for (const auto& [agent, list] : run.result.gestures)
    for (const auto& g : list) {
      ++gestures;
      REQUIRE_FALSE(g.words.empty());
      const auto& turn = run.timeline.turns[g.words.front().turn];
      INFO(agent << " " << g.id << " " << g.conceptName << " in turn " << turn.index);
      CHECK(turn.speaker == agent);
      CHECK(g.phases.start >= turn.start - 1e-9);
      if (turn.index + 1 < static_cast<int>(run.timeline.turns.size()))
        CHECK(g.phases.end <= run.timeline.turns[turn.index + 1].start + 1e-9);
      const auto& p = g.phases;
      CHECK(p.start <= p.ready + 1e-9);
      CHECK(p.ready <= p.strokeStart + 1e-9);
      CHECK(p.strokeEnd <= p.relax + 1e-9);
      CHECK(p.relax <= p.end + 1e-9);
    }
  CHECK(gestures >= 6);
  CHECK_FALSE(run.of("George").empty());  // George beats on "eighty dollars" in his turn
  CHECK(gestureOn(run.of("George"), 5, "eighty"));
}

TEST_CASE("beats for discourse-new definite references and for content with no spatial form") {
  Run run(makeTimeline(test::bankDialogue()));
  const Gesture* fifty = gestureOn(run.of("Gilbert"), 4, "fifty");
  REQUIRE(fifty);
  CHECK(fifty->type == "beat");
  CHECK(hasWord(*fifty, 4, "dollars"));  // one beat for the reference "fifty dollars"
  CHECK(fifty->phases.stroke == Approx(vowelOf(run.timeline, 4, "fifty")));
  CHECK_FALSE(fifty->superimposedOn);
  // "fifty dollars" is old by turn 6: no beat; nor the unaccented new verb "have" in turn 0.
  CHECK_FALSE(gestureOn(run.of("Gilbert"), 6, "fifty"));
  CHECK_FALSE(gestureOn(run.of("Gilbert"), 0, "have"));
}

TEST_CASE("the same timeline and seed give the same gestures and trace") {
  Run a(makeTimeline(test::bankDialogue()));
  Run b(makeTimeline(test::bankDialogue()));
  CHECK(nlohmann::json(a.result.gestures).dump() == nlohmann::json(b.result.gestures).dump());
  CHECK(patnet::formatTrace(a.result.trace) == patnet::formatTrace(b.result.trace));
  // The trace shows parse-net dispatching gest-nets and a gest-net holding after its stroke.
  const std::string trace = patnet::formatTrace(a.result.trace);
  CHECK(trace.find("parse-net:Gilbert") != std::string::npos);
  CHECK(trace.find("gest-net:check") != std::string::npos);
  CHECK(trace.find("parse-net: co-articulate") != std::string::npos);
  CHECK(trace.find("listeners do not gesture") != std::string::npos);
}

TEST_CASE("gestureRate 0 draws every called-for gesture away, gestureRate 1 draws nothing") {
  Run run(makeTimeline(test::bankDialogue()));
  run.scene.agents[0].personality.set("gestureRate", 0.0);  // Gilbert
  GestureResult r = generateGestures(run.scene, run.timeline, run.dictionary, run.limits);
  CHECK(r.gestures["Gilbert"].empty());
  CHECK_FALSE(r.gestures["George"].empty());
  CHECK(patnet::formatTrace(r.trace).find("not performed (gestureRate)") != std::string::npos);
  CHECK(patnet::formatTrace(run.result.trace).find("drew") == std::string::npos);
}
