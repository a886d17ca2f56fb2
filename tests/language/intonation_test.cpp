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

}  // namespace

TEST_CASE("Do you have a blank CHECK: nuclear accent on check, secondary on blank, a rise") {
  const auto& q = turn("Do you have a blank check?");
  REQUIRE(q.phrases.size() == 1);
  CHECK(q.mood == "question");
  CHECK(q.phrases[0].boundary == "H-H%");
  CHECK(nucleus(q.phrases[0]).text == "check");
  CHECK(accented(q) == std::vector<std::string>{"blank H*", "check H*"});
  const Word& check = word(q, "check");
  CHECK(check.info == "rheme");
  CHECK(check.focus);
  CHECK(check.status == "hearer-new");
  CHECK(check.semanticClass == "concrete");
  CHECK(check.conceptName == "check");
}

TEST_CASE("Do you have an account for the check: nuclear accent on account, the old check is unaccented") {
  const auto& q = turn("Do you have an account for the check?");
  CHECK(q.phrases[0].boundary == "H-H%");
  CHECK(nucleus(q.phrases[0]).text == "account");
  CHECK(accented(q) == std::vector<std::string>{"account H*"});
  CHECK(word(q, "account").semanticClass == "abstract");
  CHECK(word(q, "account").status == "hearer-new");
  CHECK(word(q, "check").status == "old");
  CHECK(word(q, "check").referent == "check1");
}

TEST_CASE("answers fall: Yes is its own phrase, the answer's new amount is the rheme") {
  const auto& a = turn("Yes, the account contains eighty dollars.");
  REQUIRE(a.phrases.size() == 2);
  CHECK(a.phrases[0].boundary == "L-L%");
  CHECK(a.phrases[1].boundary == "L-L%");
  CHECK(nucleus(a.phrases[0]).text == "Yes");
  CHECK(nucleus(a.phrases[1]).text == "eighty");
  CHECK(word(a, "eighty").accent == "H*");
  CHECK(word(a, "eighty").info == "rheme");
  CHECK(word(a, "account").info == "theme");
  CHECK(word(a, "contains").accent == std::nullopt);
  CHECK(word(a, "eighty").status == "discourse-new-hearer-old");
}

TEST_CASE("Get the chEck made OUT to you for fifty dollars <pause> And thEn <pause> I can withdrAw fifty dollars for you") {
  const auto& p = turn("Get the check made out to you for fifty dollars and then I can withdraw fifty dollars for you.");
  CHECK(p.act == "propose");
  REQUIRE(p.phrases.size() == 3);
  auto text = [](const IntonationalPhrase& ip) {
    std::string s;
    for (const auto& w : ip.words) s += (s.empty() ? "" : " ") + w.text;
    return s;
  };
  CHECK(text(p.phrases[0]) == "Get the check made out to you for fifty dollars");
  CHECK(text(p.phrases[1]) == "and then");
  CHECK(text(p.phrases[2]) == "I can withdraw fifty dollars for you");
  CHECK(accented(p) == std::vector<std::string>{"check L+H*", "out H*", "then H*", "withdraw H*"});
  CHECK(p.phrases[0].boundary == "L-H%");
  CHECK(p.phrases[1].boundary == "L-H%");
  CHECK(p.phrases[2].boundary == "L-L%");
  CHECK(p.phrases[0].pauseAfter > 0);
  CHECK(p.phrases[1].pauseAfter > 0);
  CHECK(p.phrases[2].pauseAfter == 0);
  CHECK(nucleus(p.phrases[0]).text == "out");
  CHECK(nucleus(p.phrases[1]).text == "then");
  CHECK(nucleus(p.phrases[2]).text == "withdraw");
  // The check is the contrasted theme (after the account), made-out the rheme.
  CHECK(word(p, "check").info == "theme");
  CHECK(word(p, "out").info == "rheme");
  CHECK(word(p, "withdraw").semanticClass == "abstract");
  CHECK(word(p, "withdraw").conceptName == "withdraw");
  CHECK(word(p, "fifty").status == "old");
}

TEST_CASE("the paper's Figure 2 and 4 lines carry what the gestures need") {
  const auto& help = turn("Will you help me get fifty dollars?");
  CHECK(word(help, "help").accent == "H*");
  CHECK(word(help, "help").semanticClass == "abstract");
  CHECK(word(help, "help").info == "rheme");
  CHECK(word(help, "fifty").status == "discourse-new-hearer-old");
  CHECK(word(help, "dollars").status == "discourse-new-hearer-old");
  const auto& write = turn("You can write the check.");
  CHECK(word(write, "write").accent == "H*");
  CHECK(word(write, "write").semanticClass == "concrete");
  CHECK(word(write, "write").status == "hearer-new");
  const auto& wait = turn("I will wait for you to withdraw fifty dollars for me.");
  CHECK(accented(wait) == std::vector<std::string>{"wait H*"});
  CHECK(word(wait, "wait").conceptName == "wait-for");
  CHECK(word(wait, "wait").status == "hearer-new");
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
