// The speak stage on hand-built utterances: a yes/no question and a statement, spoken by
// Festival with the contour of their ToBI labels, measured in the audio.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "pitch_tracker.h"
#include "scene/scene.h"
#include "speech/synthesize.h"
#include "speech_measures.h"
#include "test_support.h"

using namespace animconv;
using test::makeWord;

namespace {

// A hand-built turn with its header as the plan and say stages write it.
language::Utterance utterance(int index, std::string speaker, std::string addressee, std::string act,
                              std::string mood, std::string text, std::vector<language::IntonationalPhrase> phrases) {
  language::Utterance u;
  u.index = index;
  u.speaker = std::move(speaker);
  u.addressee = std::move(addressee);
  u.act = std::move(act);
  u.mood = std::move(mood);
  u.text = std::move(text);
  u.phrases = std::move(phrases);
  return u;
}

// A phrase whose last word carries its punctuation.
language::IntonationalPhrase phrase(std::vector<language::Word> words, std::string punctuation, std::string boundary,
                                    int nucleus, double pauseAfter = 0) {
  words.back().punctuation = std::move(punctuation);
  return {std::move(words), std::move(boundary), nucleus, pauseAfter};
}

language::Utterances questionAndAnswer() {
  language::Utterances u;
  u.scene = "bank";
  auto question = phrase({makeWord("Do"), makeWord("you"), makeWord("have", "have"), makeWord("a"),
                          makeWord("blank", "blank"), makeWord("check", "check", "H*")},
                         "?", "H-H%", 5);
  auto yes = phrase({makeWord("Yes", "", "H*")}, ",", "L-H%", 0, 0.2);
  auto rest = phrase({makeWord("I"), makeWord("have", "have", "H*"), makeWord("a"), makeWord("blank", "blank"),
                      makeWord("check", "check")},
                     ".", "L-L%", 1);
  u.turns = {utterance(0, "Gilbert", "George", "ask", "question", "Do you have a blank check?", {question}),
             utterance(1, "George", "Gilbert", "answer", "statement", "Yes, I have a blank check.", {yes, rest})};
  return u;
}

scene::Scene bankScene() { return scene::loadScene("scenes/bank.json"); }

}  // namespace

TEST_CASE("a yes/no question ends rising, a statement falling", "[speech]") {
  auto dir = test::scratchDir("speech-synthetic-ending");
  speech::Timeline t = speech::synthesize(bankScene(), questionAndAnswer(), dir);
  auto track = test::trackPitch(test::readWav(dir / "speech.wav"));
  REQUIRE(t.turns.size() == 2);
  auto q = test::turnEnding(track, t.turns[0]);
  INFO("question: end " << q.endMedian << " Hz, body " << q.bodyMedian << " Hz");
  CHECK(q.ratio() >= 1.10);
  auto s = test::turnEnding(track, t.turns[1]);
  INFO("statement: final " << s.finalMedian << " Hz, body " << s.bodyMedian << " Hz");
  CHECK(s.finalRatio() <= 0.90);
}

TEST_CASE("the accented word has the phrase's highest F0 peak", "[speech]") {
  auto dir = test::scratchDir("speech-synthetic-accent");
  speech::Timeline t = speech::synthesize(bankScene(), questionAndAnswer(), dir);
  auto track = test::trackPitch(test::readWav(dir / "speech.wav"));
  for (const auto& turn : t.turns)
    for (const auto& phrase : turn.phrases) {
      if (phrase.nucleus < 0) continue;
      const auto& nucleus = phrase.words[size_t(phrase.nucleus)];
      double peak = test::wordPeak(track, nucleus);
      for (const auto& w : phrase.words) {
        if (&w == &nucleus || !test::isContentWord(w)) continue;
        INFO(turn.text << ": " << nucleus.text << " " << peak << " Hz vs " << w.text << " " << test::wordPeak(track, w) << " Hz");
        CHECK(peak > test::wordPeak(track, w));
      }
    }
}

TEST_CASE("the timeline agrees with the audio: silent pauses, equal durations", "[speech]") {
  auto dir = test::scratchDir("speech-synthetic-timing");
  speech::Timeline t = speech::synthesize(bankScene(), questionAndAnswer(), dir);
  auto audio = test::readWav(dir / "speech.wav");
  CHECK(audio.sampleRate == t.sampleRate);
  CHECK(std::abs(audio.duration() - t.duration) <= 0.010);
  REQUIRE(t.pauses.size() >= 2);  // the turn gap and the pause after "Yes,"
  for (const auto& p : t.pauses) {
    INFO(p.kind << " pause " << p.start << ".." << p.end);
    CHECK(test::rmsBetween(audio, p.start, p.end) < 50);
  }
  // Each turn's own WAV is its stretch of speech.wav.
  for (const auto& turn : t.turns) {
    auto own = test::readWav(dir / turn.wav);
    CHECK(std::abs(own.duration() - (turn.end - turn.start)) <= 0.010);
  }
  // Words, syllables and phonemes in order, inside their turn; accents and nuclei on the clock.
  double last = 0;
  for (const auto& turn : t.turns)
    for (const auto& phrase : turn.phrases) {
      CHECK(phrase.start >= turn.start);
      CHECK(phrase.end <= turn.end + 1e-9);
      for (const auto& w : phrase.words) {
        CHECK(w.start >= last - 1e-9);
        CHECK(w.end > w.start);
        last = w.end;
        REQUIRE_FALSE(w.syllables.empty());
        for (const auto& s : w.syllables) {
          CHECK(s.vowelStart >= s.start - 1e-9);
          CHECK(s.vowelEnd <= s.end + 1e-9);
          CHECK_FALSE(s.phonemes.empty());
        }
        if (w.accent) {
          REQUIRE(w.accentPeak);
          CHECK(*w.accentPeak >= w.start);
          CHECK(*w.accentPeak <= w.end);
        }
      }
      REQUIRE(phrase.nuclearStress);
      const auto& n = phrase.words[size_t(phrase.nucleus)];
      CHECK(*phrase.nuclearStress >= n.start);
      CHECK(*phrase.nuclearStress < n.end);
    }
  // "check" is spoken with Festival's phones.
  const auto& check = t.turns[0].phrases[0].words.back();
  REQUIRE(check.syllables.size() == 1);
  std::string phones;
  for (const auto& p : check.syllables[0].phonemes) phones += p.symbol + " ";
  CHECK(phones == "ch eh k ");
}

TEST_CASE("the same utterances give the same bytes", "[speech]") {
  auto a = test::scratchDir("speech-determinism-a"), b = test::scratchDir("speech-determinism-b");
  speech::synthesize(bankScene(), questionAndAnswer(), a);
  speech::synthesize(bankScene(), questionAndAnswer(), b);
  for (const char* f : {"speech.wav", "turn-00.wav", "turn-01.wav", "speech.json"}) {
    INFO(f);
    CHECK(readFile(a / f) == readFile(b / f));
  }
}
