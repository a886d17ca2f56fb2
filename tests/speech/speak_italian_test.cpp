// The bank dialogue in Italian (scenes/banca.json) through the real stages, spoken by
// Festival's Italian voices: only the tune marks a polar question, so each one must rise in
// the audio and each statement fall; the voice's own modules fill diphones it lacks.
#include <catch2/catch.hpp>

#include "dialogue/plan_dialogue.h"
#include "language/realize.h"
#include "pitch_tracker.h"
#include "scene/scene.h"
#include "speech/synthesize.h"
#include "speech_measures.h"
#include "test_support.h"

using namespace animconv;

namespace {

// banca planned, realized and spoken once for the file's test cases.
struct Spoken {
  scene::Scene scene;
  speech::Timeline timeline;
  test::Audio audio;
};

const Spoken& spokenBanca() {
  static const Spoken run = [] {
    scene::Scene s = scene::loadScene("scenes/banca.json");
    auto utterances = language::realize(s, dialogue::planDialogue(s));
    auto dir = test::scratchDir("speech-banca");
    speech::Timeline t = speech::synthesize(s, utterances, dir);
    if (t.turns.size() != utterances.turns.size()) FAIL("a turn was not spoken");
    return Spoken{s, t, test::readWav(dir / "speech.wav")};
  }();
  return run;
}

}  // namespace

TEST_CASE("banca: each polar question rises and each statement falls in both Italian voices", "[speech]") {
  const Spoken& run = spokenBanca();
  const scene::Scene& s = run.scene;
  const speech::Timeline& t = run.timeline;
  const auto& audio = run.audio;
  auto track = test::trackPitch(audio);

  std::map<std::string, int> questions, statements;  // by voice
  for (const auto& turn : t.turns) {
    const std::string voice = s.agent(turn.speaker).voice;
    auto e = test::nuclearEnding(track, turn.phrases.back());
    INFO(turn.speaker << " (" << voice << "): " << turn.text << " (" << turn.mood << "): nucleus " << e.nucleusMedian
                      << " Hz, final 60 ms " << e.finalMedian << " Hz");
    if (turn.mood == "question") {
      ++questions[voice];
      CHECK(e.ratio() >= 1.2);
    } else if (turn.mood == "statement") {
      ++statements[voice];
      CHECK(e.ratio() <= 0.85);
    }
  }
  CHECK(questions["lp_diphone"] >= 3);  // Gilda asks the three polar questions
  CHECK(questions["pc_diphone"] >= 1);  // Giorgio's request
  CHECK(statements["lp_diphone"] >= 2);
  CHECK(statements["pc_diphone"] >= 3);

  for (const auto& p : t.pauses) {
    INFO(p.kind << " pause " << p.start << ".." << p.end);
    CHECK(test::rmsBetween(audio, p.start, p.end) < 50);
  }
}

TEST_CASE("banca: Italian phonemes, silence as pau, and no silent hole inside a phrase", "[speech]") {
  const speech::Timeline& t = spokenBanca().timeline;
  const auto& audio = spokenBanca().audio;
  bool stressedVowel = false;
  for (const auto& turn : t.turns) {
    CHECK(turn.phoneSet == "italian");
    for (const auto& ph : turn.phonemes) {
      CHECK(ph.symbol != "#");  // the Italian phone set's silence is the timeline's pau
      stressedVowel = stressedVowel || ph.symbol == "a1" || ph.symbol == "e1" || ph.symbol == "o1";
    }
    // "Ho un": the voices have no o1-u1 diphone; without the voice's MAP_segments Festival
    // puts 50 ms of digital silence there. No 30 ms stretch inside a phrase is that quiet.
    for (const auto& phrase : turn.phrases) {
      INFO(turn.text);
      for (double at = phrase.start; at + 0.03 <= phrase.end; at += 0.01) {
        INFO(at);
        CHECK(test::rmsBetween(audio, at, at + 0.03) > 20);
      }
    }
  }
  CHECK(stressedVowel);
}
