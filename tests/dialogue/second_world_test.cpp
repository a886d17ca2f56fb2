// A second world in another domain (buying a train ticket), planned, realized and accented
// by the same code as the bank.
#include <catch2/catch.hpp>

#include "bank_variants.h"

namespace {
const animconv::language::Word* findWord(const animconv::language::Utterance& u, const std::string& text) {
  for (const auto& p : u.phrases)
    for (const auto& w : p.words)
      if (w.text == text) return &w;
  return nullptr;
}
}  // namespace

TEST_CASE("the train world is planned and said by the same rules") {
  auto s = animconv::scene::loadScene("scenes/train.json");
  auto d = animconv::dialogue::planDialogue(s);
  auto u = animconv::language::realize(s, d);
  CHECK(animconv::language::transcript(u) ==
        "Tom: Will you help me get the ticket?\n"
        "Clara: Do you have a valid card?\n"
        "Tom: Yes, I have a valid card.\n"
        "Clara: Does the card allow at least forty dollars?\n"
        "Tom: Yes, the card allows two hundred dollars.\n"
        "Clara: Get the ticket paid with the card and then I can give the ticket to you.\n"
        "Tom: All right, let's get the ticket paid with the card.\n"
        "Clara: You can pay forty dollars for the ticket.\n"
        "Tom: I will wait for you to give the ticket to me.\n"
        "Clara: All right.\n");
  CHECK(d.outcome == "goals-achieved");
  // The same accents as the bank's: a new adjective and noun in the question, contrastive
  // theme on the ticket after the card, "paid" and "then" and "give" in the rheme.
  CHECK(findWord(u.turns[1], "valid")->accent == "H*");
  CHECK(findWord(u.turns[1], "card")->accent == "H*");
  CHECK(u.turns[1].phrases[0].boundary == "H-H%");
  const auto& proposal = u.turns[5];
  REQUIRE(proposal.phrases.size() == 3);
  CHECK(proposal.phrases[0].words[2].text == "ticket");
  CHECK(proposal.phrases[0].words[2].accent == "L+H*");
  CHECK(proposal.phrases[0].words[3].text == "paid");
  CHECK(proposal.phrases[0].words[3].accent == "H*");
  CHECK(proposal.phrases[1].words[1].accent == "H*");
  CHECK(findWord(proposal, "give")->accent == "H*");
  CHECK(findWord(u.turns[0], "ticket")->status == "discourse-new-hearer-old");
}

TEST_CASE("in the train world a card too low for the fare ends the plan") {
  nlohmann::json j;
  {
    std::ifstream in("scenes/train.json");
    j = nlohmann::json::parse(in);
  }
  for (auto* list : {&j["world"]["facts"], &j["world"]["agents"]["Tom"]["beliefs"]})
    for (auto& a : *list)
      if (a[0] == "limit") a[2] = 25;
  auto t = animconv::scene::loadSceneText(j.dump(), "train-low.json");
  std::string text = animconv::test::dialogueText(t);
  CHECK(text.find("Tom: No, the card allows twenty-five dollars.\nClara: I cannot help you get the ticket.\n") !=
        std::string::npos);
}
