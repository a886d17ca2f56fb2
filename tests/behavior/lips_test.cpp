// Lip shapes (§4.9): the viseme table covers Festival's phone set, the three passes keep the
// lips closed on m, b, p and let deformable phonemes take on their neighbours' shapes.
#include <catch2/catch.hpp>

#include <algorithm>

#include "behavior/lips.h"
#include "behavior/visemes.h"
#include "core/time.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;

namespace {
VisemeTable table() { return VisemeTable::load("models/visemes.json"); }

double weightOf(const LipKey& k, const std::string& v) {
  for (const auto& [name, w] : k.weights)
    if (name == v) return w;
  return 0;
}
}  // namespace

TEST_CASE("every phoneme of Festival's radio phone set has a viseme") {
  // /usr/share/festival/radio_phones.scm: the set kal_diphone and ked_diphone speak.
  const std::vector<std::string> radio = {"aa", "ae", "ah", "ao", "aw", "ax", "axr", "ay", "b", "ch", "d", "dh",
                                          "dx", "eh", "el", "em", "en", "er", "ey", "f", "g", "hh", "hv", "ih",
                                          "iy", "jh", "k", "l", "m", "n", "nx", "ng", "ow", "oy", "p", "r",
                                          "s", "sh", "t", "th", "uh", "uw", "v", "w", "y", "z", "zh", "pau", "brth"};
  const VisemeTable t = table();
  for (const auto& p : radio) {
    INFO(p);
    const PhonemeShape& s = t.shapeOf(p);
    CHECK(std::find(kVisemes.begin(), kVisemes.end(), s.viseme) != kVisemes.end());
  }
  for (const auto& p : {"m", "b", "p"}) CHECK(t.shapeOf(p).viseme == "A");
  CHECK(t.shapeOf("f").viseme == "G");
  CHECK(t.shapeOf("uw").viseme == "F");
  CHECK(t.shapeOf("aa").viseme == "D");
  CHECK(t.shapeOf("pau").viseme == "X");
  CHECK_THROWS_WITH(t.shapeOf("qq"), Catch::Contains("no viseme for the radio phoneme 'qq'"));
}

TEST_CASE("lips are closed on m, b and p at the frame rate") {
  const auto tl = test::makeTimeline({{.speaker = "George",
                                        .addressee = "Gilbert",
                                        .phrases = {{{test::spelled("maybe", {"m", "ey", "b", "iy"}, true),
                                                      test::spelled("pop", {"p", "aa", "p"}),
                                                      test::spelled("mob", {"m", "aa", "b"})}}},
                                        .act = "answer",
                                        .mood = "statement"}},
                                      0.2, 0.07);
  const auto keys = lipShapes(tl, "George", table(), 30);
  REQUIRE(keys.size() == static_cast<size_t>(frameCount(tl.duration, 30)));
  int bilabials = 0;
  for (const auto& turn : tl.turns)
    for (const auto& ref : speech::phonemesOf(turn)) {
      const auto& p = *ref.phoneme;
      if (p.symbol != "m" && p.symbol != "b" && p.symbol != "p") continue;
      ++bilabials;
      const auto& k = keys[std::llround(0.5 * (p.start + p.end) * 30)];
      INFO(p.symbol << " at " << p.start);
      CHECK(k.viseme == "A");
      CHECK(weightOf(k, "A") > 0.99);
    }
  CHECK(bilabials == 6);
  // Rest before and after speech, and for the agent that only listens.
  CHECK(keys.front().viseme == "X");
  CHECK(keys.back().viseme == "X");
  for (const auto& k : lipShapes(tl, "Gilbert", table(), 30)) CHECK(k.viseme == "X");
}

TEST_CASE("coarticulation: deformable phonemes take on their neighbours' shapes, bilabials keep theirs") {
  const VisemeTable t = table();
  // "stew": s t uw: anticipatory lip rounding spreads over both consonants.
  std::vector<speech::Phoneme> stew = {{"pau", 0, 0.2}, {"s", 0.2, 0.3}, {"t", 0.3, 0.36}, {"uw", 0.36, 0.5},
                                       {"pau", 0.5, 0.8}};
  auto targets = characteristicShapes(stew, t);
  CHECK(targets[1].weights[visemeIndex("F")] == 0);
  coarticulate(targets, t);
  const double roundS = targets[1].weights[visemeIndex("F")];
  const double roundT = targets[2].weights[visemeIndex("F")];
  CHECK(roundS > 0.05);
  CHECK(roundT > roundS * 0.9);                       // t is nearer the vowel and more deformable
  CHECK(targets[3].weights[visemeIndex("F")] == 1);   // uw is the dominant shape: unchanged
  // Spatial constraint: s before a wide-open vowel opens far less than it rounds before uw.
  std::vector<speech::Phoneme> sa = {{"pau", 0, 0.2}, {"s", 0.2, 0.3}, {"aa", 0.3, 0.45}, {"pau", 0.45, 0.8}};
  auto open = characteristicShapes(sa, t);
  coarticulate(open, t);
  CHECK(open[1].weights[visemeIndex("D")] > 0);
  CHECK(open[1].weights[visemeIndex("D")] < roundS);
  // A bilabial keeps its closure whatever surrounds it.
  std::vector<speech::Phoneme> ama = {{"aa", 0, 0.1}, {"m", 0.1, 0.18}, {"aa", 0.18, 0.3}};
  auto closed = characteristicShapes(ama, t);
  coarticulate(closed, t);
  CHECK(closed[1].weights[visemeIndex("A")] == 1);
  // Weights stay a convex combination.
  for (const auto& target : targets) {
    double sum = 0;
    for (double w : target.weights) sum += w;
    CHECK(sum == Approx(1));
  }
}

TEST_CASE("coarticulation does not cross a pause and is limited in time") {
  const VisemeTable t = table();
  std::vector<speech::Phoneme> far = {{"s", 0, 0.1}, {"pau", 0.1, 0.6}, {"uw", 0.6, 0.8}};
  auto a = characteristicShapes(far, t);
  coarticulate(a, t);
  CHECK(a[0].weights[visemeIndex("F")] == 0);
  std::vector<speech::Phoneme> slow = {{"k", 0, 0.5}, {"uw", 0.5, 1.0}};  // centres 0.5 s apart
  auto b = characteristicShapes(slow, t);
  coarticulate(b, t);
  CHECK(b[0].weights[visemeIndex("F")] == 0);
}
