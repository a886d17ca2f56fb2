// The planner on the paper's bank world and on worlds changed from it (§2.1, §4.1).
#include <catch2/catch.hpp>

#include "bank_variants.h"

using animconv::test::bankWith;
using animconv::test::dialogueText;
using nlohmann::json;

namespace {

const char* kFragment =
    "Gilbert: Do you have a blank check?\n"
    "George: Yes, I have a blank check.\n"
    "Gilbert: Do you have an account for the check?\n"
    "George: Yes, I have an account for the check.\n"
    "Gilbert: Does the account contain at least fifty dollars?\n"
    "George: Yes, the account contains eighty dollars.\n"
    "Gilbert: Get the check made out to you for fifty dollars and then I can withdraw fifty dollars for you.\n"
    "George: All right, let's get the check made out to me for fifty dollars.\n";

void eraseFacts(json& list, const std::string& predicate) {
  json kept = json::array();
  for (auto& a : list)
    if (a[0] != predicate) kept.push_back(a);
  list = kept;
}

void setBalance(json& j, int dollars) {
  for (auto* list : {&j["world"]["facts"], &j["world"]["agents"]["George"]["beliefs"]})
    for (auto& a : *list)
      if (a[0] == "contains") a[2] = dollars;
}

}  // namespace

TEST_CASE("the bank world plans the paper's fragment, contiguous and in order, inside the whole dialogue") {
  auto s = animconv::scene::loadScene("scenes/bank.json");
  std::string text = dialogueText(s);
  INFO(text);
  CHECK(text.find(kFragment) != std::string::npos);
  CHECK(text.rfind("George: Will you help me get fifty dollars?\n", 0) == 0);
  CHECK(text.find("Gilbert: You can write the check.\n") != std::string::npos);
  CHECK(text.find("George: I will wait for you to withdraw fifty dollars for me.\n") != std::string::npos);
  CHECK(text.find("Gilbert: All right.\n") != std::string::npos);
}

TEST_CASE("goals change: Gilbert adopts George's goal, George adopts writing the check") {
  auto s = animconv::scene::loadScene("scenes/bank.json");
  auto d = animconv::dialogue::planDialogue(s);
  bool gilbertHelps = false, georgeWrites = false, performed = false;
  for (const auto& e : d.events) {
    if (e.type == "adopt-goal" && e.agent == "Gilbert" && e.helping == "George" && e.atom.at(0) == "has-money")
      gilbertHelps = true;
    if (e.type == "adopt-goal" && e.agent == "George" && e.atom.at(0) == "made-out-to") georgeWrites = true;
    if (e.type == "perform" && e.agent == "Gilbert" && e.action == "withdraw") performed = true;
  }
  CHECK(gilbertHelps);
  CHECK(georgeWrites);
  CHECK(performed);
  CHECK(d.outcome == "goals-achieved");
  CHECK(d.turns.at(1).act == "ask");
  CHECK(d.turns.at(2).act == "answer");
  CHECK(d.turns.at(7).act == "propose");
  CHECK(d.turns.at(8).act == "accept");
}

TEST_CASE("George has no blank check: he says so and Gilbert says the goal cannot be met") {
  auto s = bankWith([](json& j) {
    eraseFacts(j["world"]["facts"], "blank");
    eraseFacts(j["world"]["agents"]["George"]["beliefs"], "blank");
  });
  auto d = animconv::dialogue::planDialogue(s);
  CHECK(animconv::language::transcript(animconv::language::realize(s, d)) ==
        "George: Will you help me get fifty dollars?\n"
        "Gilbert: Do you have a blank check?\n"
        "George: No, I do not have a blank check.\n"
        "Gilbert: I cannot help you get fifty dollars.\n");
  CHECK(d.outcome == "goal-abandoned");
}

TEST_CASE("the account holds thirty dollars: the answer says so and the goal cannot be met") {
  auto s = bankWith([](json& j) { setBalance(j, 30); });
  std::string text = dialogueText(s);
  CHECK(text.find("George: No, the account contains thirty dollars.\n"
                  "Gilbert: I cannot help you get fifty dollars.\n") != std::string::npos);
  CHECK(text.find("made out") == std::string::npos);
}

TEST_CASE("George wants another amount: every mention of it follows") {
  auto s = bankWith([](json& j) { j["world"]["agents"]["George"]["goals"] = json::parse(R"([["has-money", "George", 75]])"); });
  std::string text = dialogueText(s);
  CHECK(text.find("George: Will you help me get seventy-five dollars?\n") != std::string::npos);
  CHECK(text.find("Gilbert: Does the account contain at least seventy-five dollars?\n"
                  "George: Yes, the account contains eighty dollars.\n"
                  "Gilbert: Get the check made out to you for seventy-five dollars and then I can withdraw "
                  "seventy-five dollars for you.\n") != std::string::npos);
  CHECK(text.find("fifty") == std::string::npos);
}

TEST_CASE("an amount beyond the balance fails at the comparison") {
  auto s = bankWith([](json& j) { j["world"]["agents"]["George"]["goals"] = json::parse(R"([["has-money", "George", 100]])"); });
  std::string text = dialogueText(s);
  CHECK(text.find("Gilbert: Does the account contain at least one hundred dollars?\n"
                  "George: No, the account contains eighty dollars.\n"
                  "Gilbert: I cannot help you get one hundred dollars.\n") != std::string::npos);
}

TEST_CASE("other agent names: the same dialogue between Alice and Bob") {
  auto s = bankWith([](json& j) {
    std::string w = j["world"].dump();
    for (auto [from, to] : {std::pair{"\"Gilbert\"", "\"Alice\""}, std::pair{"\"George\"", "\"Bob\""}})
      for (size_t at; (at = w.find(from)) != std::string::npos;) w.replace(at, std::string(from).size(), to);
    j["world"] = json::parse(w);
    j["agents"][0]["name"] = "Alice";
    j["agents"][1]["name"] = "Bob";
  });
  std::string text = dialogueText(s);
  CHECK(text.rfind("Bob: Will you help me get fifty dollars?\nAlice: Do you have a blank check?\n", 0) == 0);
  CHECK(text.find("Alice: Get the check made out to you for fifty dollars and then I can withdraw fifty dollars for you.\n"
                  "Bob: All right, let's get the check made out to me for fifty dollars.\n") != std::string::npos);
  CHECK(text.find("George") == std::string::npos);
}

TEST_CASE("a fact Gilbert already believes is not asked, the check is then discourse-new but hearer-old") {
  auto s = bankWith([](json& j) {
    j["world"]["agents"]["Gilbert"]["beliefs"] = json::parse(R"([["has", "George", "check1"], ["blank", "check1"]])");
  });
  auto u = animconv::language::realize(s, animconv::dialogue::planDialogue(s));
  std::string text = animconv::language::transcript(u);
  CHECK(text.find("blank") == std::string::npos);
  REQUIRE(u.turns.size() > 2);
  CHECK(u.turns[1].text == "Do you have an account for the check?");
  const auto& words = u.turns[1].phrases.at(0).words;
  CHECK(words.back().text == "check");
  CHECK(words.back().status == "discourse-new-hearer-old");
}

TEST_CASE("answers come from the answerer's beliefs, not from what is true") {
  // George believes his check is blank although it is not: he says what he believes.
  auto s = bankWith([](json& j) { eraseFacts(j["world"]["facts"], "blank"); });
  CHECK(dialogueText(s).find("George: Yes, I have a blank check.\n") != std::string::npos);
}

TEST_CASE("a world whose goal no action achieves ends by saying so") {
  auto s = bankWith([](json& j) {
    json kept = json::array();
    for (auto& a : j["world"]["actions"])
      if (a["name"] != "withdraw") kept.push_back(a);
    j["world"]["actions"] = kept;
  });
  auto d = animconv::dialogue::planDialogue(s);
  CHECK(animconv::language::transcript(animconv::language::realize(s, d)) == "George: I cannot get fifty dollars.\n");
  CHECK(d.outcome == "goal-abandoned");
}

TEST_CASE("a plan library that loops is cut off by the bounded search") {
  auto s = bankWith([](json& j) {
    j["world"]["actions"][1]["preconditions"].push_back(json::parse(R"(["has-money", "?customer", "?amount"])"));
  });
  std::string text = dialogueText(s);
  CHECK(text.find("Gilbert: I cannot help you get fifty dollars.\n") != std::string::npos);
}

TEST_CASE("a world with no goal is a located error") {
  auto s = bankWith([](json& j) { j["world"]["agents"]["George"]["goals"] = json::array(); });
  try {
    animconv::dialogue::planDialogue(s);
    FAIL("expected an error");
  } catch (const animconv::Error& e) {
    CHECK(e.isInputError());
    CHECK(std::string(e.what()).find("world.agents") != std::string::npos);
    CHECK(e.loc().line > 0);
  }
}

TEST_CASE("a bad world is a located error naming what was expected") {
  CHECK_THROWS_WITH(bankWith([](json& j) { j["world"]["facts"].push_back(json::parse(R"(["owns", "George", "check1"])")); }),
                    Catch::Contains("unknown predicate 'owns'"));
  CHECK_THROWS_WITH(bankWith([](json& j) { j["world"]["facts"].push_back(json::parse(R"(["has", "George"])")); }),
                    Catch::Contains("takes 2 arguments"));
  CHECK_THROWS_WITH(bankWith([](json& j) { j["world"]["entities"][0]["concept"] = "cheque"; }),
                    Catch::Contains("world.entities[0].concept"));
}

TEST_CASE("dialogue.json round-trips through its contract") {
  auto s = animconv::scene::loadScene("scenes/bank.json");
  auto d = animconv::dialogue::planDialogue(s);
  animconv::dialogue::Dialogue back = nlohmann::json(d).get<animconv::dialogue::Dialogue>();
  CHECK(nlohmann::json(back) == nlohmann::json(d));
}
