#include <catch2/catch.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/json_fields.h"

namespace fields_test {

using animconv::jsonBase;
using animconv::jsonField;
using animconv::jsonFieldIf;
using animconv::JsonRule;

struct Syllable {
  double start = 0, end = 0;
};
constexpr auto jsonFields(const Syllable*) {
  return std::tuple{jsonField("start", &Syllable::start), jsonField("end", &Syllable::end)};
}

struct Word {
  std::string text;
  std::optional<std::string> conceptName;  // JSON "concept"
  std::vector<Syllable> syllables;
  std::map<std::string, std::string> notes;
};
constexpr auto jsonFields(const Word*) {
  return std::tuple{jsonField("text", &Word::text, JsonRule::Required), jsonField("concept", &Word::conceptName),
                    jsonField("syllables", &Word::syllables), jsonField("notes", &Word::notes, JsonRule::OmitEmpty)};
}

// A word with its times: the word's own fields at the same level.
struct TimedWord : Word {
  double start = 0;
  bool answer = false;
  bool polarity = true;
};
constexpr auto jsonFields(const TimedWord*) {
  return std::tuple{jsonBase<Word>(), jsonField("start", &TimedWord::start), jsonField("answer", &TimedWord::answer),
                    jsonFieldIf("polarity", &TimedWord::polarity, [](const TimedWord& w) { return w.answer; })};
}

}  // namespace fields_test

using animconv::Json;
using fields_test::TimedWord;
using fields_test::Word;

TEST_CASE("a field list writes every member under its key, and reads back the same value") {
  TimedWord w;
  w.text = "check";
  w.conceptName = "check";
  w.syllables = {{0.5, 0.75}};
  w.start = 0.5;
  const Json j = w;
  CHECK(j.dump() ==
        R"({"answer":false,"concept":"check","start":0.5,"syllables":[{"end":0.75,"start":0.5}],"text":"check"})");
  const TimedWord back = j.get<TimedWord>();
  CHECK(back.text == "check");
  CHECK(back.conceptName == std::optional<std::string>("check"));
  REQUIRE(back.syllables.size() == 1);
  CHECK(back.syllables[0].end == 0.75);
  CHECK(back.start == 0.5);
}

TEST_CASE("OmitEmpty and a predicate leave a field out, and absent fields keep their defaults") {
  TimedWord w;
  w.text = "no";
  w.answer = true;
  w.polarity = false;
  w.notes = {{"why", "an answer"}};
  const Json j = w;
  CHECK(j.at("polarity") == false);
  CHECK(j.at("notes").at("why") == "an answer");
  CHECK(j.at("concept").is_null());

  const TimedWord back = Json::parse(R"({"text": "yes"})").get<TimedWord>();
  CHECK(back.text == "yes");
  CHECK_FALSE(back.conceptName);
  CHECK(back.polarity);
  CHECK(back.notes.empty());
}

TEST_CASE("a required field that is absent, or a value that is not an object, is an error") {
  CHECK_THROWS_AS(Json::parse(R"({"concept": "check"})").get<Word>(), Json::out_of_range);
  CHECK_THROWS_AS(Json::parse(R"([1, 2])").get<Word>(), Json::type_error);
  CHECK_THROWS_AS(Json::parse(R"({"text": 3})").get<Word>(), Json::type_error);
}

TEST_CASE("forEachJsonField walks the base's fields first, then the type's own") {
  std::vector<std::string> keys;
  animconv::forEachJsonField<TimedWord>([&](const auto& field) { keys.push_back(field.key); });
  CHECK(keys == std::vector<std::string>{"text", "concept", "syllables", "notes", "start", "answer", "polarity"});
}
