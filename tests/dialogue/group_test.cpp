// The planner among three and four minds (scenes/bank-manager.json, scenes/pharmacy.json):
// every act has a speaker and an addressee, every agent present hears it and learns from it, a
// step of a third agent is asked of them, and a question about someone present who was not
// asked is answered by them.
#include <catch2/catch.hpp>

#include <algorithm>

#include "dialogue/beliefs.h"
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

const Dialogue& pharmacy() {
  static const Dialogue d = planDialogue(scene::loadScene("scenes/pharmacy.json"));
  return d;
}

json pharmacyJson() { return scene::loadScene("scenes/pharmacy.json").document->json(); }

std::vector<std::string> whoToWhom(const Dialogue& d) {
  std::vector<std::string> out;
  for (const auto& t : d.turns) out.push_back(who(t));
  return out;
}

// Removes every atom of `predicate` from a list of atoms.
void erase(json& atoms, const std::string& predicate) {
  json kept = json::array();
  for (const auto& a : atoms)
    if (a[0] != predicate) kept.push_back(a);
  atoms = kept;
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

TEST_CASE("the turn order among four: the addressee, the bystanders in scene order, the speaker") {
  const std::vector<std::string> group{"Phil", "Pam", "Dora", "Nina"};
  Turn t;
  t.speaker = "Dora";
  t.addressee = "Phil";
  CHECK(turnOrder(group, &t) == std::vector<size_t>{0, 1, 3, 2});
  t.speaker = "Pam";
  t.addressee = "Dora";
  CHECK(turnOrder(group, &t) == std::vector<size_t>{2, 0, 3, 1});
  t.speaker = "Nina";
  t.addressee = "Pam";
  CHECK(turnOrder(group, &t) == std::vector<size_t>{1, 0, 2, 3});
  CHECK(turnOrder(group, nullptr) == std::vector<size_t>{0, 1, 2, 3});
}

TEST_CASE("pharmacy: who speaks to whom among four") {
  const Dialogue& d = pharmacy();
  INFO(Catch::StringMaker<std::vector<std::string>>::convert(whoToWhom(d)));
  REQUIRE(d.outcome == "goals-achieved");
  CHECK(whoToWhom(d) == std::vector<std::string>{
                            "Pam>Phil request",   // will you help me get the medicine
                            "Phil>Dora request",  // only a prescribed medicine: he asks the doctor
                            "Dora>Phil ask",      // does Pam have a fever
                            "Pam>Dora answer",    // Phil does not know; Pam, who heard, answers her
                            "Dora>Phil propose",  // I can prescribe the medicine for Pam
                            "Phil>Dora accept",
                            "Phil>Pam propose",   // I can give the medicine to you
                            "Pam>Phil accept",
                        });
  // The question is about Pam and put to Phil; what it asks comes from the prescription's schema.
  const Turn& ask = d.turns.at(2);
  CHECK(ask.content.atoms.at(0) == Atom{"ill-with", "Pam", "?fever"});
  CHECK(ask.content.types.at("?fever") == "fever");
  // The doctor prescribes before the pharmacist gives the medicine.
  std::vector<std::string> performed;
  for (const auto& e : d.events)
    if (e.type == "perform") performed.push_back(e.agent + " " + e.action);
  CHECK(performed == std::vector<std::string>{"Dora prescribe", "Phil dispense"});
}

TEST_CASE("pharmacy: the bystander never speaks and believes every answered fact") {
  const Dialogue& d = pharmacy();
  for (const auto& t : d.turns) {
    INFO(who(t));
    CHECK(t.speaker != "Nina");
    CHECK(t.addressee != "Nina");
  }
  int answers = 0;
  for (const auto& t : d.turns) {
    if (t.act != "answer" || !t.content.known) continue;
    ++answers;
    std::vector<Atom> facts = t.content.atoms;
    for (const auto& q : t.content.parts.at(0).atoms) facts.push_back(substitute(q, t.content.binding));
    for (const auto& a : facts) {
      INFO(who(t) << " " << Json(a).dump());
      CHECK(believedAfter(d, "Nina", a) == t.index);
    }
  }
  CHECK(answers == 1);
  // What the pharmacist's proposal says he can do tells her what it needs: he has the medicine.
  CHECK(believedAfter(d, "Nina", {"has", "Phil", "medicine1"}) == 6);
  // The pharmacist, who was asked, learns Pam's fever from her answer to the doctor.
  CHECK(believedAfter(d, "Phil", {"ill-with", "Pam", "fever1"}) == 3);
}

TEST_CASE("pharmacy: the order of the agents in the scene changes nothing of the dialogue") {
  const Dialogue& d = pharmacy();
  for (const std::vector<size_t>& order : {std::vector<size_t>{3, 2, 1, 0}, std::vector<size_t>{1, 3, 0, 2}}) {
    json j = pharmacyJson();
    json agents = json::array();
    for (size_t i : order) agents.push_back(j["agents"][i]);
    j["agents"] = agents;
    const Dialogue other = planDialogue(scene::loadSceneText(j.dump(2), "pharmacy-reordered.json"));
    CHECK(whoToWhom(other) == whoToWhom(d));
    CHECK(other.outcome == d.outcome);
  }
}

TEST_CASE("pharmacy: a medicine already prescribed needs no doctor, who then says nothing") {
  json j = pharmacyJson();
  for (const char* who : {"Phil", "Pam"}) j["world"]["agents"][who]["beliefs"].push_back({"prescribed", "medicine1", "Pam"});
  j["world"]["facts"].push_back({"prescribed", "medicine1", "Pam"});
  const Dialogue d = planDialogue(scene::loadSceneText(j.dump(2), "pharmacy-prescribed.json"));
  REQUIRE(d.outcome == "goals-achieved");
  CHECK(whoToWhom(d) == std::vector<std::string>{"Pam>Phil request", "Phil>Pam propose", "Pam>Phil accept"});
}

TEST_CASE("pharmacy: without a fever the doctor cannot prescribe, and the pharmacist cannot help") {
  json j = pharmacyJson();
  erase(j["world"]["facts"], "ill-with");
  erase(j["world"]["agents"]["Pam"]["beliefs"], "ill-with");
  const Dialogue d = planDialogue(scene::loadSceneText(j.dump(2), "pharmacy-no-fever.json"));
  INFO(Catch::StringMaker<std::vector<std::string>>::convert(whoToWhom(d)));
  CHECK(d.outcome == "goal-abandoned");
  REQUIRE(d.turns.size() >= 5);
  CHECK(who(d.turns[3]) == "Pam>Dora answer");
  CHECK_FALSE(d.turns[3].content.polarity);
  CHECK(who(d.turns[4]) == "Dora>Phil inform");
  CHECK(d.turns[4].content.kind == "cannot");
  CHECK(who(d.turns.back()) == "Phil>Pam inform");
  CHECK(d.turns.back().content.kind == "cannot");
  for (const auto& e : d.events) CHECK(e.type != "perform");
}
