// Speaking of a third agent in a group (scenes/bank-manager.json, scenes/pharmacy.json): a name
// at first, a pronoun while the agent is in the centre of attention and no other fits it, the
// agreement that goes with each, and the addressee called by name when the speaker turns to an
// agent who had no part in the turn before.
#include <catch2/catch.hpp>

#include <fstream>

#include "dialogue/plan_dialogue.h"
#include "language/realize.h"
#include "scene/scene.h"
#include "test_support.h"

using namespace animconv;
using nlohmann::json;

namespace {

json sceneJson(const std::string& name) { return scene::loadScene("scenes/" + name + ".json").document->json(); }

language::Utterances said(const json& j, const std::string& name) {
  const scene::Scene s = scene::loadSceneText(j.dump(2), name + ".json");
  return language::realize(s, dialogue::planDialogue(s));
}

std::vector<std::string> lines(const language::Utterances& u) {
  std::vector<std::string> out;
  for (const auto& t : u.turns) out.push_back(t.speaker + ">" + t.addressee + ": " + t.text);
  return out;
}

bool has(const std::vector<std::string>& all, const std::string& line) {
  return std::find(all.begin(), all.end(), line) != all.end();
}

void setPronoun(json& j, const std::string& agent, const std::string& pronoun) {
  for (auto& a : j["agents"])
    if (a["name"] == agent) {
      if (pronoun.empty()) a.erase("pronoun");
      else a["pronoun"] = pronoun;
    }
}

// Gilbert saw George's passport: Alice's question about it is his to answer.
json gilbertSawThePassport() {
  json j = sceneJson("bank-manager");
  j["world"]["agents"]["Gilbert"]["beliefs"].push_back({"has", "George", "passport1"});
  return j;
}

}  // namespace

TEST_CASE("bank-manager: the manager is called by name, George spoken of by name and then as he") {
  const auto said_ = said(sceneJson("bank-manager"), "bank-manager");
  const auto u = lines(said_);
  INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
  REQUIRE(u.size() == 17);
  CHECK(u[7] == "Gilbert>Alice: Alice, will you help me get five hundred dollars approved for George?");
  CHECK(u[8] == "Alice>Gilbert: Does he have a passport?");
  CHECK(u[9] == "George>Alice: Yes, I have a passport.");
  CHECK(u[10] == "Alice>Gilbert: Gilbert, I can approve five hundred dollars for George.");
  CHECK(u[12] == "Gilbert>George: George, get the check made out to you for five hundred dollars and then I can "
                 "withdraw five hundred dollars for you.");
  // No other turn calls its addressee: each answers or goes on with one who had a part in the last.
  std::vector<int> called;
  for (const auto& t : said_.turns)
    if (t.phrases.front().words.front().text == t.addressee) called.push_back(t.index);
  CHECK(called == std::vector<int>{7, 10, 12});
}

TEST_CASE("a vocative is its own phrase: the name accented, a continuation rise, a short pause") {
  const auto u = said(sceneJson("bank-manager"), "bank-manager");
  const auto& request = u.turns.at(7);
  REQUIRE(request.phrases.size() == 2);
  const auto& vocative = request.phrases[0];
  REQUIRE(vocative.words.size() == 1);
  CHECK(vocative.words[0].text == "Alice");
  CHECK(vocative.words[0].referent == "Alice");
  CHECK(vocative.words[0].accent == "H*");
  CHECK(vocative.words[0].punctuation == ",");
  CHECK(vocative.boundary == "L-H%");
  CHECK(vocative.pauseAfter > 0);
  // The request itself is said as in the dyad: a yes/no question, its nucleus on the new "approved".
  const auto& rest = request.phrases[1];
  CHECK(rest.words.front().text == "will");
  CHECK(rest.boundary == "H-H%");
  CHECK(rest.words.at(size_t(rest.nucleus)).text == "approved");
  // "he" refers to George and is no accent's bearer; "George" said by name is old.
  const auto& question = u.turns.at(8);
  CHECK(question.phrases[0].words[1].text == "he");
  CHECK(question.phrases[0].words[1].referent == "George");
  CHECK_FALSE(question.phrases[0].words[1].accent);
  CHECK(request.phrases[1].words.back().status == "old");
}

TEST_CASE("third-person agreement: he has, she has, they have, and a name without a pronoun") {
  SECTION("he") {
    const auto u = lines(said(gilbertSawThePassport(), "bank-manager-seen"));
    INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
    CHECK(has(u, "Alice>Gilbert: Does he have a passport?"));
    CHECK(has(u, "Gilbert>Alice: Yes, he has a passport."));
  }
  SECTION("they") {
    json j = gilbertSawThePassport();
    setPronoun(j, "George", "they");
    const auto u = lines(said(j, "bank-manager-they"));
    INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
    CHECK(has(u, "Alice>Gilbert: Do they have a passport?"));
    CHECK(has(u, "Gilbert>Alice: Yes, they have a passport."));
  }
  SECTION("no pronoun: the name every time") {
    json j = gilbertSawThePassport();
    setPronoun(j, "George", "");
    const auto u = lines(said(j, "bank-manager-named"));
    INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
    CHECK(has(u, "Alice>Gilbert: Does George have a passport?"));
    CHECK(has(u, "Gilbert>Alice: Yes, George has a passport."));
  }
  SECTION("she, in the pharmacy") {
    json j = sceneJson("pharmacy");
    j["world"]["agents"]["Phil"]["beliefs"].push_back({"ill-with", "Pam", "fever1"});
    const auto u = lines(said(j, "pharmacy-phil-knows"));
    INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
    CHECK(has(u, "Dora>Phil: Does she have a fever?"));
    CHECK(has(u, "Phil>Dora: Yes, she has a fever."));
  }
}

TEST_CASE("a pronoun another agent spoken of would fit too is said as the name") {
  // Phil spoke of Pam; Dora then speaks of Nina and of Pam in one turn. Whether Pam can be "her"
  // there depends on whether Nina, named just before, is a "she" too.
  auto canPrescribeFor = [](const std::string& patient) {
    dialogue::Content c;
    c.kind = "do";
    c.agent = "Dora";
    c.action = "prescribe";
    c.arguments = {{"?doctor", "Dora"}, {"?patient", patient}, {"?medicine", "medicine1"}, {"?fever", "fever1"}};
    dialogue::Content can;
    can.kind = "can";
    can.parts = {c};
    return can;
  };
  for (const std::string nina : {"she", "he"}) {
    json j = sceneJson("pharmacy");
    setPronoun(j, "Nina", nina);
    const scene::Scene s = scene::loadSceneText(j.dump(2), "pharmacy-" + nina + ".json");
    dialogue::Dialogue d = dialogue::planDialogue(s);
    d.turns.resize(2);  // "Will you help me get the medicine?", "Dora, will you help me get ... for Pam?"
    dialogue::Turn both;
    both.index = 2;
    both.speaker = "Dora";
    both.addressee = "Phil";
    both.act = "propose";
    both.content.kind = "sequence";
    both.content.parts = {canPrescribeFor("Nina"), canPrescribeFor("Pam")};
    d.turns.push_back(both);
    const auto u = language::realize(s, d);
    INFO(language::transcript(u));
    CHECK(u.turns[1].text == "Dora, will you help me get the medicine prescribed for Pam?");
    CHECK(u.turns[2].text == "I can prescribe the medicine for Nina and then I can prescribe the medicine for " +
                                 std::string(nina == "she" ? "Pam." : "her."));
  }
}

TEST_CASE("a passive frame whose subject is an amount: is five hundred dollars approved") {
  // Without the manager's and the teller's approvals in the plan library, the approval is a fact
  // to ask George about, not a state to bring about.
  json j = sceneJson("bank-manager");
  json actions = json::array();
  for (const auto& a : j["world"]["actions"])
    if (a["name"] != "approve" && a["name"] != "authorize") actions.push_back(a);
  j["world"]["actions"] = actions;
  const auto u = lines(said(j, "bank-manager-no-approval"));
  INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
  CHECK(has(u, "Gilbert>George: Is five hundred dollars approved for you?"));
  CHECK(has(u, "George>Gilbert: No, five hundred dollars is not approved for me."));
}

TEST_CASE("animconv say takes three and four agents: the group's turns as they are said") {
  for (const std::string name : {"bank-manager", "pharmacy"}) {
    const auto dir = test::scratchDir("say-group-" + name);
    const std::string scene = "scenes/" + name + ".json";
    for (const std::string stage : {"plan", "say"}) {
      auto r = test::runCommand(test::animconvBinary() + " " + stage + " " + scene + " --out " + dir.string() + " -q");
      INFO(stage << ": " << r.output);
      REQUIRE(r.exitCode == 0);
    }
    const auto u = lines(language::readUtterances(dir / "utterances.json"));
    INFO(Catch::StringMaker<std::vector<std::string>>::convert(u));
    if (name == "bank-manager") {
      CHECK(u.at(7) == "Gilbert>Alice: Alice, will you help me get five hundred dollars approved for George?");
      CHECK(u.at(8) == "Alice>Gilbert: Does he have a passport?");
      CHECK(u.at(10) == "Alice>Gilbert: Gilbert, I can approve five hundred dollars for George.");
    } else {
      CHECK(u == std::vector<std::string>{
                     "Pam>Phil: Will you help me get the medicine?",
                     "Phil>Dora: Dora, will you help me get the medicine prescribed for Pam?",
                     "Dora>Phil: Does she have a fever?",
                     "Pam>Dora: Yes, I have a fever.",
                     "Dora>Phil: Phil, I can prescribe the medicine for Pam.",
                     "Phil>Dora: All right.",
                     "Phil>Pam: Pam, I can give the medicine to you.",
                     "Pam>Phil: All right.",
                 });
    }
  }
}
