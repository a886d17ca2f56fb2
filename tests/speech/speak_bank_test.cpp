// The paper's bank dialogue (§2.1) through the real pipeline: planned, realized with its
// intonation, spoken; the audio measured with the pitch tracker.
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

const speech::Word* findWord(const speech::Phrase& p, const std::string& lemma) {
  for (const auto& w : p.words)
    if (w.lemma == lemma || w.text == lemma) return &w;
  return nullptr;
}

}  // namespace

TEST_CASE("bank dialogue: questions rise, statements fall, accents peak, pauses are silent", "[speech]") {
  scene::Scene s = scene::loadScene("scenes/bank.json");
  auto utterances = language::realize(s, dialogue::planDialogue(s));
  auto dir = test::scratchDir("speech-bank");
  speech::Timeline t = speech::synthesize(s, utterances, dir);
  auto audio = test::readWav(dir / "speech.wav");
  auto track = test::trackPitch(audio);
  REQUIRE(t.turns.size() == utterances.turns.size());

  int questions = 0, statements = 0;
  for (const auto& turn : t.turns) {
    auto e = test::turnEnding(track, turn);
    INFO(turn.speaker << ": " << turn.text << " (" << turn.mood << "): end " << e.endMedian << " Hz, body "
                      << e.bodyMedian << " Hz");
    if (turn.mood == "question") {
      ++questions;
      CHECK(e.ratio() >= 1.10);
    } else if (turn.mood == "statement") {
      ++statements;
      CHECK(e.finalRatio() <= 0.90);
    }
  }
  CHECK(questions >= 2);
  CHECK(statements >= 2);

  // "check" in the first question that accents it ("Do you have a blank check?"), "account" in
  // the second ("Do you have an account for the check?"): the accented word's peak is above
  // every other content word of its phrase.
  for (const std::string accented : {"check", "account"}) {
    const speech::Phrase* phrase = nullptr;
    const speech::Word* word = nullptr;
    for (const auto& turn : t.turns)
      for (const auto& p : turn.phrases)
        if (const speech::Word* w = findWord(p, accented); w && w->accent && turn.mood == "question" && !word) {
          phrase = &p;
          word = w;
        }
    INFO(accented);
    REQUIRE(word);
    double peak = test::wordPeak(track, *word);
    for (const auto& w : phrase->words) {
      if (&w == word || !test::isContentWord(w)) continue;
      INFO(word->text << " " << peak << " Hz vs " << w.text << " " << test::wordPeak(track, w) << " Hz");
      CHECK(peak > test::wordPeak(track, w));
    }
  }

  CHECK(std::abs(audio.duration() - t.duration) <= 0.010);
  for (const auto& p : t.pauses) {
    INFO(p.kind << " pause " << p.start << ".." << p.end);
    CHECK(test::rmsBetween(audio, p.start, p.end) < 50);
  }
}
