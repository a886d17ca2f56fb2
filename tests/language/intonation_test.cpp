// Information structure and intonation of the bank dialogue (§2.1, §4.1, §4.2, §4.8).
#include <catch2/catch.hpp>

#include "dialogue/plan_dialogue.h"
#include "language/en/numbers.h"
#include "language/realize.h"
#include "scene/scene.h"

using animconv::language::IntonationalPhrase;
using animconv::language::Utterance;
using animconv::language::Utterances;
using animconv::language::Word;

namespace {

const Utterances& bank() {
  static const Utterances u = [] {
    auto s = animconv::scene::loadScene("scenes/bank.json");
    return animconv::language::realize(s, animconv::dialogue::planDialogue(s));
  }();
  return u;
}

const Utterance& turn(const std::string& text) {
  for (const auto& t : bank().turns)
    if (t.text == text) return t;
  FAIL("no turn '" << text << "'");
  throw;
}

std::vector<std::string> accented(const Utterance& u) {
  std::vector<std::string> out;
  for (const auto& p : u.phrases)
    for (const auto& w : p.words)
      if (w.accent) out.push_back(w.text + " " + *w.accent);
  return out;
}

const Word& nucleus(const IntonationalPhrase& p) {
  REQUIRE(p.nucleus >= 0);
  return p.words.at(p.nucleus);
}

const Word& word(const Utterance& u, const std::string& text, int nth = 0) {
  for (const auto& p : u.phrases)
    for (const auto& w : p.words)
      if (w.text == text && nth-- == 0) return w;
  FAIL("no word '" << text << "' in '" << u.text << "'");
  throw;
}

// What a word is marked with, as far as a test cares: an empty field is not checked, an
// accent "none" is no accent.
struct Marks {
  std::string accent = "", info = "", status = "", semanticClass = "", conceptName = "", referent = "";
};

void checkMarks(const Word& w, const Marks& m) {
  INFO("word '" << w.text << "'");
  if (!m.accent.empty()) CHECK(w.accent.value_or("none") == m.accent);
  if (!m.info.empty()) CHECK(w.info == m.info);
  if (!m.status.empty()) CHECK(w.status == m.status);
  if (!m.semanticClass.empty()) CHECK(w.semanticClass == m.semanticClass);
  if (!m.conceptName.empty()) CHECK(w.conceptName == m.conceptName);
  if (!m.referent.empty()) CHECK(w.referent == m.referent);
}

// A phrase's words, its boundary tone, the word of its nucleus and whether a pause follows.
void checkPhrase(const IntonationalPhrase& ip, const std::string& words, const std::string& boundary,
                 const std::string& nucleusWord, bool pauseAfter) {
  std::string text;
  for (const auto& w : ip.words) text += (text.empty() ? "" : " ") + w.text;
  CHECK(text == words);
  CHECK(ip.boundary == boundary);
  CHECK(nucleus(ip).text == nucleusWord);
  CHECK((ip.pauseAfter > 0) == pauseAfter);
}

}  // namespace

TEST_CASE("Do you have a blank CHECK: nuclear accent on check, secondary on blank, a rise") {
  const auto& q = turn("Do you have a blank check?");
  REQUIRE(q.phrases.size() == 1);
  CHECK(q.mood == "question");
  CHECK(q.phrases[0].boundary == "H-H%");
  CHECK(nucleus(q.phrases[0]).text == "check");
  CHECK(accented(q) == std::vector<std::string>{"blank H*", "check H*"});
  const Word& check = word(q, "check");
  checkMarks(check, {.info = "rheme", .status = "hearer-new", .semanticClass = "concrete", .conceptName = "check"});
  CHECK(check.focus);
}

TEST_CASE("Do you have an account for the check: nuclear accent on account, the old check is unaccented") {
  const auto& q = turn("Do you have an account for the check?");
  CHECK(q.phrases[0].boundary == "H-H%");
  CHECK(nucleus(q.phrases[0]).text == "account");
  CHECK(accented(q) == std::vector<std::string>{"account H*"});
  checkMarks(word(q, "account"), {.status = "hearer-new", .semanticClass = "abstract"});
  checkMarks(word(q, "check"), {.status = "old", .referent = "check1"});
}

TEST_CASE("answers fall: Yes is its own phrase, the answer's new amount is the rheme") {
  const auto& a = turn("Yes, the account contains eighty dollars.");
  REQUIRE(a.phrases.size() == 2);
  CHECK(a.phrases[0].boundary == "L-L%");
  CHECK(a.phrases[1].boundary == "L-L%");
  CHECK(nucleus(a.phrases[0]).text == "Yes");
  CHECK(nucleus(a.phrases[1]).text == "eighty");
  checkMarks(word(a, "eighty"), {.accent = "H*", .info = "rheme", .status = "discourse-new-hearer-old"});
  checkMarks(word(a, "account"), {.info = "theme"});
  checkMarks(word(a, "contains"), {.accent = "none"});
}

TEST_CASE("Get the chEck made OUT to you for fifty dollars <pause> And thEn <pause> I can withdrAw fifty dollars for you") {
  const auto& p = turn("Get the check made out to you for fifty dollars and then I can withdraw fifty dollars for you.");
  CHECK(p.act == "propose");
  REQUIRE(p.phrases.size() == 3);
  CHECK(accented(p) == std::vector<std::string>{"check L+H*", "out H*", "then H*", "withdraw H*"});
  checkPhrase(p.phrases[0], "Get the check made out to you for fifty dollars", "L-H%", "out", true);
  checkPhrase(p.phrases[1], "and then", "L-H%", "then", true);
  checkPhrase(p.phrases[2], "I can withdraw fifty dollars for you", "L-L%", "withdraw", false);
  // The check is the contrasted theme (after the account), made-out the rheme.
  checkMarks(word(p, "check"), {.info = "theme"});
  checkMarks(word(p, "out"), {.info = "rheme"});
  checkMarks(word(p, "withdraw"), {.semanticClass = "abstract", .conceptName = "withdraw"});
  checkMarks(word(p, "fifty"), {.status = "old"});
}

TEST_CASE("the paper's Figure 2 and 4 lines carry what the gestures need") {
  const auto& help = turn("Will you help me get fifty dollars?");
  checkMarks(word(help, "help"), {.accent = "H*", .info = "rheme", .semanticClass = "abstract"});
  checkMarks(word(help, "fifty"), {.status = "discourse-new-hearer-old"});
  checkMarks(word(help, "dollars"), {.status = "discourse-new-hearer-old"});
  const auto& write = turn("You can write the check.");
  checkMarks(word(write, "write"), {.accent = "H*", .status = "hearer-new", .semanticClass = "concrete"});
  const auto& wait = turn("I will wait for you to withdraw fifty dollars for me.");
  CHECK(accented(wait) == std::vector<std::string>{"wait H*"});
  checkMarks(word(wait, "wait"), {.status = "hearer-new", .conceptName = "wait-for"});
  CHECK(turn("All right.").phrases.at(0).boundary == "L-L%");
}

TEST_CASE("every phrase has its nucleus on its last accent and the words make the text") {
  for (const auto& t : bank().turns) {
    std::string text;
    for (const auto& p : t.phrases) {
      REQUIRE(p.nucleus >= 0);
      for (size_t i = p.nucleus + 1; i < p.words.size(); ++i) CHECK(!p.words[i].accent);
      for (const auto& w : p.words) text += (text.empty() ? "" : " ") + w.text + w.punctuation;
    }
    CHECK(text == t.text);
  }
}

TEST_CASE("the same scene gives the same utterances, and they survive utterances.json") {
  auto s = animconv::scene::loadScene("scenes/bank.json");
  auto again = animconv::language::realize(s, animconv::dialogue::planDialogue(s));
  CHECK(nlohmann::json(again) == nlohmann::json(bank()));
  CHECK(nlohmann::json(nlohmann::json(bank()).get<Utterances>()) == nlohmann::json(bank()));
}

TEST_CASE("numbers are said as words") {
  using animconv::language::en::numberWords;
  CHECK(numberWords(50) == "fifty");
  CHECK(numberWords(80) == "eighty");
  CHECK(numberWords(75) == "seventy-five");
  CHECK(numberWords(100) == "one hundred");
  CHECK(numberWords(1250) == "one thousand two hundred fifty");
  CHECK(numberWords(std::string("12.5")).empty());
}
