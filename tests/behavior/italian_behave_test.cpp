// The bank in Italian (scenes/banca.json) through the real stages: the gestures are keyed by
// concept, so the same rules put them on the Italian words that realize the concepts, timed to
// those words' accented vowels; the lips read the Italian phone table; the BML says it.
#include <catch2/catch.hpp>

#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "behavior/behave.h"
#include "behavior/score.h"
#include "behavior/visemes.h"
#include "core/model_files.h"
#include "scene/scene.h"
#include "speech/synthesize.h"
#include "speech/timeline.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace animconv;
using namespace animconv::behavior;

namespace {

struct Run {
  fs::path dir;
  speech::Timeline timeline;
  Score score;
};

const Run& runOf(const std::string& scene) {
  static std::map<std::string, Run> runs;
  auto it = runs.find(scene);
  if (it != runs.end()) return it->second;
  const fs::path dir = test::scratchDir("behavior-italian-" + scene);
  const auto r = test::runCommand(test::animconvBinary() + " run scenes/" + scene +
                                  ".json --quiet --stop-before animate --out " + dir.string());
  if (r.exitCode != 0) FAIL("animconv run " << scene << " failed: " << r.output);
  return runs[scene] = Run{dir, speech::readTimeline(dir / "speech.json"), readScore(dir / "score.json")};
}

const speech::Word& wordOf(const speech::Timeline& t, const WordRef& ref) {
  return t.turns[ref.turn].phrases[ref.phrase].words[ref.word];
}

}  // namespace

TEST_CASE("banca: the iconic for 'check' strokes on 'assegno', as on 'check' in English") {
  const Run& it = runOf("banca");
  const Run& en = runOf("bank");
  for (const Run* run : {&it, &en}) {
    const std::string teller = run == &it ? "Gilda" : "Gilbert";
    const Gesture* check = nullptr;
    for (const auto& g : run->score.agent(teller).gestures)
      if (g.conceptName == "check" && g.type == "iconic" && !check) check = &g;
    REQUIRE(check);
    CHECK_FALSE(check->aborted);
    REQUIRE_FALSE(check->words.empty());
    CHECK(check->words.front().turn == 1);
    const speech::Word& w = wordOf(run->timeline, check->words.front());
    INFO(w.text << " stroke " << check->phases.stroke);
    CHECK(w.text == (run == &it ? "assegno" : "check"));
    REQUIRE(w.accent);
    REQUIRE(w.stressedSyllable >= 0);
    const speech::Syllable& s = w.syllables[static_cast<size_t>(w.stressedSyllable)];
    if (run == &it) {
      // assegno: the stressed syllable is Festival's e1.
      bool e1 = false;
      for (const auto& p : s.phonemes) e1 = e1 || p.symbol == "e1";
      CHECK(e1);
    }
    CHECK(check->phases.stroke <= s.vowelStart + 1e-9);
    CHECK(check->phases.stroke >= s.vowelStart - 0.1);
  }
}

TEST_CASE("banca: the same concepts get the same kinds of gesture as in English, on their Italian words") {
  const Run& it = runOf("banca");
  const Run& en = runOf("bank");
  auto kinds = [](const Score& score) {
    std::multiset<std::string> out;
    for (const auto& a : score.agents)
      for (const auto& g : a.gestures)
        if (g.type != "beat") out.insert(g.conceptName + " " + g.type);
    return out;
  };
  CHECK(kinds(it.score) == kinds(en.score));
  CHECK(kinds(it.score).size() >= 4);
  // Every representational gesture of banca is on a word of its concept.
  for (const auto& a : it.score.agents)
    for (const auto& g : a.gestures) {
      if (g.type == "beat" || g.words.empty()) continue;
      bool onConcept = false;
      for (const auto& ref : g.words) onConcept = onConcept || wordOf(it.timeline, ref).conceptName == g.conceptName;
      INFO(g.id << " " << g.conceptName);
      CHECK(onConcept);
    }
}

TEST_CASE("banca: lips open on Italian vowels and BML blocks say xml:lang") {
  const Run& it = runOf("banca");
  for (const auto& a : it.score.agents) {
    double widest = 0;  // viseme D, wide open: the Italian a, a1
    for (const auto& key : a.lips)
      for (const auto& [viseme, weight] : key.weights)
        if (viseme == "D") widest = std::max(widest, weight);
    INFO(a.agent);
    CHECK(widest > 0.3);
  }
  std::ifstream in(it.dir / "bml" / "turn-01.xml");
  std::stringstream xml;
  xml << in.rdbuf();
  CHECK(xml.str().find("xml:lang=\"it\"") != std::string::npos);
  std::ifstream en(runOf("bank").dir / "bml" / "turn-01.xml");
  std::stringstream exml;
  exml << en.rdbuf();
  CHECK(exml.str().find("xml:lang=\"en\"") != std::string::npos);
}

TEST_CASE("the lips' tables cover every phone Festival's phone sets of the scene's voices can produce") {
  const scene::Scene s = scene::loadScene("scenes/banca.json");
  const auto sets = speech::phoneSetsOf(s);
  REQUIRE(sets.count("italian"));
  const auto& phones = sets.at("italian");
  CHECK(phones.size() == 41);  // festlex-ifd: 14 vowels, j w, 24 consonants, the silence
  CHECK(std::count(phones.begin(), phones.end(), "pau") == 1);
  const VisemeTable table = VisemeTable::load(findModelFile(s.file, "visemes.json"));
  CHECK_NOTHROW(table.checkCovers("italian", phones));
  CHECK_NOTHROW(checkInputs(s, sets));
  // A phone the table lacks is named.
  std::vector<std::string> more = phones;
  more.push_back("xx");
  CHECK_THROWS_WITH(table.checkCovers("italian", more), Catch::Contains("no viseme for the italian phoneme 'xx'"));
  CHECK_THROWS_WITH(table.checkCovers("greek", phones), Catch::Contains("no phoneme table for Festival's phone set 'greek'"));
}
