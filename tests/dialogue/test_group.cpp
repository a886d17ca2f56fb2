// The planner among three minds (scenes/bank-manager.json): every act has a speaker and an
// addressee, every agent present hears it and learns from it, a step of a third agent is asked
// of them, and a question about someone present who was not asked is answered by them.
#include <catch2/catch.hpp>

#include <algorithm>

#include "dialogue/plan_dialogue.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::dialogue;
using nlohmann::json;

namespace {

std::string who(const Turn& t) { return t.speaker + ">" + t.addressee + " " + t.act; }

// The turn at which `agent` came to believe `atom`, or -2 when it never did.
int believedAfter(const Dialogue& d, const std::string& agent, const Atom& atom) {
  for (const auto& e : d.events)
    if (e.type == "believe" && e.agent == agent && e.atom == atom) return e.afterTurn;
  return -2;
}

const Dialogue& bankManager() {
  static const Dialogue d = planDialogue(scene::loadScene("scenes/bank-manager.json"));
  return d;
}

}  // namespace

TEST_CASE("the turn order: the addressee, then the bystanders in scene order, then the speaker") {
  const std::vector<std::string> group{"Gilbert", "George", "Alice"};
  Turn t;
  t.speaker = "Gilbert";
  t.addressee = "Alice";
  CHECK(turnOrder(group, &t) == std::vector<size_t>{2, 1, 0});
  t.speaker = "Alice";
  t.addressee = "Gilbert";
  CHECK(turnOrder(group, &t) == std::vector<size_t>{0, 1, 2});
  // Nobody addressed yet: scene order. In a dyad: the addressee, then the speaker.
  CHECK(turnOrder(group, nullptr) == std::vector<size_t>{0, 1, 2});
  t.speaker = "George";
  t.addressee = "Gilbert";
  CHECK(turnOrder({"Gilbert", "George"}, &t) == std::vector<size_t>{0, 1});
  t.speaker = "Gilbert";
  t.addressee = "George";
  CHECK(turnOrder({"Gilbert", "George"}, &t) == std::vector<size_t>{1, 0});
}

TEST_CASE("bank-manager: who speaks to whom") {
  const Dialogue& d = bankManager();
  std::vector<std::string> turns;
  for (const auto& t : d.turns) turns.push_back(who(t));
  INFO(Catch::StringMaker<std::vector<std::string>>::convert(turns));
  REQUIRE(d.outcome == "goals-achieved");
  const std::vector<std::string> opening{
      "George>Gilbert request",  // will you help me get five hundred dollars
      "Gilbert>George ask",      // a blank check
      "George>Gilbert answer",
      "Gilbert>George ask",      // an account for the check
      "George>Gilbert answer",
      "Gilbert>George ask",      // at least five hundred dollars
      "George>Gilbert answer",
      "Gilbert>Alice request",   // more than he may pay out: the teller asks the manager
      "Alice>Gilbert ask",       // does George have a passport
      "George>Alice answer",     // Gilbert does not know; George, who heard, answers her
      "Alice>Gilbert propose",   // I can approve it
      "Gilbert>Alice accept",
      "Gilbert>George propose",  // get the check made out to you ... then I can withdraw
      "George>Gilbert accept",
  };
  REQUIRE(turns.size() > opening.size());
  CHECK(std::vector<std::string>(turns.begin(), turns.begin() + opening.size()) == opening);
  // The addressee of every question and request speaks next.
  for (size_t i = 0; i + 1 < d.turns.size(); ++i)
    if (d.turns[i].act == "request" || (d.turns[i].act == "ask" && d.turns[i].addressee != "Gilbert")) {
      INFO(i);
      CHECK(d.turns[i + 1].speaker == d.turns[i].addressee);
    }
  // Alice's delegated step is done by her; the withdrawal by Gilbert.
  bool approved = false, withdrawn = false;
  for (const auto& e : d.events) {
    if (e.type == "perform" && e.action == "approve") approved = e.agent == "Alice";
    if (e.type == "perform" && e.action == "withdraw") withdrawn = e.agent == "Gilbert" && approved;
  }
  CHECK(approved);
  CHECK(withdrawn);
}

TEST_CASE("bank-manager: an overhearer learns, and does not ask what it overheard") {
  const Dialogue& d = bankManager();
  // Alice heard George tell Gilbert what his account holds; Gilbert heard George tell Alice of
  // his passport: each believes it from the turn it was said, to someone else.
  const int balance = believedAfter(d, "Alice", {"contains", "account1", "800"});
  REQUIRE(balance >= 0);
  CHECK(d.turns[size_t(balance)].speaker == "George");
  CHECK(d.turns[size_t(balance)].addressee == "Gilbert");
  const int passport = believedAfter(d, "Gilbert", {"has", "George", "passport1"});
  REQUIRE(passport >= 0);
  CHECK(d.turns[size_t(passport)].addressee == "Alice");
  // Her approval needs the account's balance too, but she asks only about the passport.
  int aliceAsks = 0;
  for (const auto& t : d.turns)
    if (t.speaker == "Alice" && t.act == "ask") {
      ++aliceAsks;
      CHECK(t.content.atoms.at(0).at(0) == "has");
      CHECK(t.content.types.at(t.content.atoms.at(0).at(2)) == "passport");
    }
  CHECK(aliceAsks == 1);
}

TEST_CASE("bank-manager: within his limit the teller approves himself and the manager says nothing") {
  auto j = scene::loadScene("scenes/bank-manager.json").document->json();
  j["world"]["agents"]["George"]["goals"][0][2] = 150;
  const Dialogue d = planDialogue(scene::loadSceneText(j.dump(2), "bank-manager-150.json"));
  REQUIRE(d.outcome == "goals-achieved");
  for (const auto& t : d.turns) {
    INFO(who(t));
    CHECK(t.speaker != "Alice");
    CHECK(t.addressee != "Alice");
  }
  bool authorized = false;
  for (const auto& e : d.events)
    if (e.type == "perform" && e.action == "authorize") authorized = e.agent == "Gilbert";
  CHECK(authorized);
}

TEST_CASE("a bystander changes nothing of the bank dialogue, and hears all of it") {
  auto j = scene::loadScene("scenes/bank.json").document->json();
  j["agents"].push_back({{"name", "Alice"}, {"role", "customer"}, {"voice", "kal_diphone"},
                         {"figure", {{"model", "jack-tall"}}}, {"position", {0, 0, -0.8}}});
  j["world"]["agents"]["Alice"] = {{"goals", json::array()}, {"beliefs", json::array()}};
  const Dialogue dyad = planDialogue(scene::loadScene("scenes/bank.json"));
  const Dialogue group = planDialogue(scene::loadSceneText(j.dump(2), "bank-bystander.json"));
  REQUIRE(group.turns.size() == dyad.turns.size());
  for (size_t i = 0; i < dyad.turns.size(); ++i) {
    INFO(i);
    CHECK(Json(group.turns[i]) == Json(dyad.turns[i]));
  }
  CHECK(group.outcome == dyad.outcome);
  CHECK(believedAfter(group, "Alice", {"contains", "account1", "80"}) >= 0);
  CHECK(believedAfter(group, "Alice", {"blank", "check1"}) >= 0);
}
