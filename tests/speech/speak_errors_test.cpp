// Bad input to the speak stage: one clear error naming the voice or the turn, nothing written.
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scene/scene.h"
#include "speech/synthesize.h"
#include "speech_measures.h"
#include "test_support.h"

using namespace animconv;
using test::makeWord;

namespace {

language::Utterances oneTurn(std::vector<language::Word> words) {
  language::Utterances u;
  language::Utterance t;
  t.index = 0;
  t.speaker = "Gilbert";
  t.mood = "statement";
  if (!words.empty()) {
    language::IntonationalPhrase p;
    p.words = std::move(words);
    t.phrases = {p};
  }
  u.turns = {t};
  return u;
}

std::string errorOf(const scene::Scene& s, const language::Utterances& u, const std::filesystem::path& dir) {
  try {
    speech::synthesize(s, u, dir);
  } catch (const Error& e) {  // an InputError, or an Error located in the scene
    if (!e.isInputError()) throw;
    return e.what();
  }
  return "";
}

bool isEmptyDir(const std::filesystem::path& dir) {
  return std::filesystem::directory_iterator(dir) == std::filesystem::directory_iterator();
}

}  // namespace

TEST_CASE("an unknown voice is an error naming the installed voices", "[speech]") {
  std::string text = readFile("scenes/bank.json");
  text.replace(text.find("ked_diphone"), 11, "nobody_diphone");
  scene::Scene s = scene::loadSceneText(text, "bank-unknown-voice.json");
  auto dir = test::scratchDir("speech-unknown-voice");
  std::string err = errorOf(s, oneTurn({makeWord("Hello")}), dir);
  CHECK_THAT(err, Catch::Contains("nobody_diphone"));
  CHECK_THAT(err, Catch::Contains("kal_diphone"));
  CHECK_THAT(err, Catch::Contains("ked_diphone"));
  CHECK(isEmptyDir(dir));
}

TEST_CASE("an empty turn or unsayable characters are errors naming the turn", "[speech]") {
  scene::Scene s = scene::loadScene("scenes/bank.json");
  auto dir = test::scratchDir("speech-bad-turn");
  std::string empty = errorOf(s, oneTurn({}), dir);
  CHECK_THAT(empty, Catch::Contains("turn 0 (Gilbert)"));
  CHECK_THAT(empty, Catch::Contains("empty"));
  std::string symbols = errorOf(s, oneTurn({makeWord("Hello"), makeWord("\xe2\x82\xac\xe2\x82\xac")}), dir);
  CHECK_THAT(symbols, Catch::Contains("turn 0 (Gilbert)"));
  CHECK_THAT(symbols, Catch::Contains("cannot say"));
  std::string blank = errorOf(s, oneTurn({makeWord("")}), dir);
  CHECK_THAT(blank, Catch::Contains("turn 0 (Gilbert)"));
  CHECK(isEmptyDir(dir));
}

TEST_CASE("animconv speak without utterances.json names the stage that makes it", "[speech]") {
  auto dir = test::scratchDir("speech-cli-missing");
  auto r = test::runCommand(test::animconvBinary() + " speak scenes/bank.json --out " + dir.string());
  CHECK(r.exitCode == kExitBadInput);
  CHECK_THAT(r.output, Catch::Contains("say"));
}
