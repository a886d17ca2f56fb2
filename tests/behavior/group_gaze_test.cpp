// Gaze and head in a group (dyad.h, gaze_net.h): the three-agent bank and the four-agent
// pharmacy through the real stages (plan, say, speak with Festival, behave), then the gaze
// nets again on the same speech over many seeds, to check the group rule's probabilities:
// who looks at whom per role, the speaker's glances at bystanders, the look at the next
// speaker, and the addressee's back-channel nods against a bystander's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "behavior/dyad.h"
#include "behavior/gaze_net.h"
#include "behavior/score.h"
#include "core/error.h"
#include "core/json_document.h"
#include "scene/scene.h"
#include "speech/timeline.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::behavior;

namespace {

constexpr int kSeeds = 200;

struct GroupRun {
  std::filesystem::path dir;
  scene::Scene scene;
  speech::Timeline timeline;
};

GroupRun stagesOn(const std::string& name) {
  const auto dir = test::scratchDir("group-gaze-" + name);
  const std::string scene = "scenes/" + name + ".json";
  for (const char* stage : {"plan", "say", "speak", "behave"}) {
    const auto r = test::runCommand(test::animconvBinary() + " " + stage + " " + scene + " --quiet --out " + dir.string());
    if (r.exitCode != 0) FAIL("animconv " << stage << " " << scene << " failed: " << r.output);
  }
  return {dir, scene::loadScene(scene), speech::readTimeline(dir / "speech.json")};
}

const GroupRun& bankManager() {
  static const GroupRun run = stagesOn("bank-manager");
  return run;
}
const GroupRun& pharmacy() {
  static const GroupRun run = stagesOn("pharmacy");
  return run;
}

GazeResult gazeWithSeed(const GroupRun& run, uint64_t seed) {
  scene::Scene s = run.scene;
  s.seed = seed;
  return runGazeNets(s, run.timeline, DyadModel::load(s, "models/gaze-defaults.json"));
}

// The shift that holds at `time` (§4.10: a gaze holds until changed).
const GazeShift& heldAt(const std::vector<GazeShift>& shifts, double time) {
  const GazeShift* held = &shifts.front();
  for (const auto& g : shifts)
    if (g.start <= time + 1e-9) held = &g;
  return *held;
}

bool looksAt(const GazeShift& g, const std::string& agent) { return g.target == "other" && g.at == agent; }

struct Counts {
  int glances = 0, accentLooks = 0;                   // the speaker's looks on later accents
  int bystanderAtSpeaker = 0, bystanderStarts = 0;    // a bystander's look at the turn's start
  int addresseeAtSpeakerAtEnd = 0, addressees = 0;    // listeners at the turn's end
  int bystanderAtSpeakerAtEnd = 0, bystanders = 0;
  int speakerAtBystanderAfterStart = 0, starts = 0;   // the speaker just after the turn's start
  int yieldLooks = 0, yieldLooksAtNext = 0;           // end-of-turn looks, at the next speaker
  int addresseeNods = 0, bystanderNods = 0;           // back-channel nods in turns with a pause
  int addresseeSlots = 0, bystanderSlots = 0;
};

Counts countOver(const GroupRun& run) {
  Counts c;
  const auto& turns = run.timeline.turns;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const GazeResult r = gazeWithSeed(run, static_cast<uint64_t>(seed));
    for (const auto& t : r.trace) {
      if (t.from == "accent" && t.to == "speaker-glances-at-bystander-and-nods") ++c.glances;
      // After the turn's first accent the look may go to a bystander (the first is the addressee's).
      if (t.from == "accent" && t.to == "speaker-gazes-at-listener-and-nods" &&
          t.why.find("at the addressee") != std::string::npos)
        ++c.accentLooks;
      if (t.from == "bystander") ++c.bystanderStarts;
      if (t.from == "bystander" && t.to == "bystander-looks-at-speaker") ++c.bystanderAtSpeaker;
    }
    for (size_t i = 0; i < turns.size(); ++i) {
      const speech::Turn& turn = turns[i];
      const std::string next = i + 1 < turns.size() ? turns[i + 1].speaker : "";
      const auto& speakerGaze = r.gaze.at(turn.speaker);
      const GazeShift& early = heldAt(speakerGaze, turn.phonemes.front().end);
      ++c.starts;
      if (early.target == "other" && early.at != turn.addressee) ++c.speakerAtBystanderAfterStart;
      for (const auto& g : speakerGaze)
        if (g.node == "end-of-turn" && g.start >= turn.start && g.start <= turn.end) {
          ++c.yieldLooks;
          if (g.at == (!next.empty() && next != turn.speaker ? next : turn.addressee)) ++c.yieldLooksAtNext;
        }
      const bool pauses = std::any_of(run.timeline.pauses.begin(), run.timeline.pauses.end(), [&](const auto& p) {
        return p.kind == "phrase" && p.turn == turn.index;
      });
      for (const auto& a : run.scene.agents) {
        if (a.name == turn.speaker) continue;
        const bool addressee = a.name == turn.addressee;
        const bool atSpeaker = looksAt(heldAt(r.gaze.at(a.name), turn.end - 1e-3), turn.speaker);
        (addressee ? c.addressees : c.bystanders) += 1;
        (addressee ? c.addresseeAtSpeakerAtEnd : c.bystanderAtSpeakerAtEnd) += atSpeaker;
        if (!pauses) continue;
        (addressee ? c.addresseeSlots : c.bystanderSlots) += 1;
        for (const auto& h : r.head.at(a.name))
          if (h.node == "back-channel" && h.start >= turn.start && h.start < turn.end)
            (addressee ? c.addresseeNods : c.bystanderNods) += 1;
      }
    }
  }
  return c;
}

double share(int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0; }

void checkGroupRule(const GroupRun& run) {
  const Counts c = countOver(run);
  const DyadModel model = DyadModel::load(run.scene, "models/gaze-defaults.json");
  const BystanderTable& by = model.bystanders();
  INFO("glances " << c.glances << "/" << c.glances + c.accentLooks << ", bystander at speaker at start "
                  << c.bystanderAtSpeaker << "/" << c.bystanderStarts << ", at the turn's end: addressee "
                  << c.addresseeAtSpeakerAtEnd << "/" << c.addressees << ", bystander " << c.bystanderAtSpeakerAtEnd
                  << "/" << c.bystanders << ", yield looks " << c.yieldLooksAtNext << "/" << c.yieldLooks
                  << ", back-channel nods: addressee " << c.addresseeNods << "/" << c.addresseeSlots << ", bystander "
                  << c.bystanderNods << "/" << c.bystanderSlots);
  // The speaker's accent looks go to a bystander as often as the table says.
  REQUIRE(c.glances + c.accentLooks > 300);
  CHECK(share(c.glances, c.glances + c.accentLooks) == Approx(by.speakerGlances).margin(0.05));
  // A bystander looks at the speaker at the turn's start as often as the table says, else at the addressee.
  REQUIRE(c.bystanderStarts > 400);
  CHECK(share(c.bystanderAtSpeaker, c.bystanderStarts) == Approx(by.looksAtSpeaker).margin(0.05));
  // The speaker faces the addressee from the turn's start (or looks away, §4.8), never a bystander.
  CHECK(c.speakerAtBystanderAfterStart == 0);
  // Yielding the floor, the speaker looks at the next speaker, every time.
  REQUIRE(c.yieldLooks > 100);
  CHECK(c.yieldLooksAtNext == c.yieldLooks);
  // Listeners look at the speaker: by the turn's end most of them do.
  CHECK(share(c.addresseeAtSpeakerAtEnd, c.addressees) > 0.6);
  CHECK(share(c.bystanderAtSpeakerAtEnd, c.bystanders) > 0.75);
  // The addressee back-channels more than a bystander.
  REQUIRE(c.bystanderSlots > 100);
  CHECK(share(c.addresseeNods, c.addresseeSlots) > 1.5 * share(c.bystanderNods, c.bystanderSlots));
  CHECK(c.bystanderNods > 0);
}

}  // namespace

TEST_CASE("group gaze: in the three-agent bank, speaker, addressee and bystander follow the group rule over many seeds") {
  checkGroupRule(bankManager());
}

TEST_CASE("group gaze: in the four-agent pharmacy, speaker, addressee and bystanders follow the group rule over many seeds") {
  checkGroupRule(pharmacy());
}

TEST_CASE("group gaze: the teller yields to the customer who answers the manager's question put to the teller") {
  // bank-manager: Alice asks Gilbert whether George has a passport; George, who overheard, answers.
  const GroupRun& run = bankManager();
  const auto& turns = run.timeline.turns;
  int asked = -1;
  for (size_t i = 0; i + 1 < turns.size(); ++i)
    if (turns[i].speaker == "Alice" && turns[i].addressee == "Gilbert" && turns[i + 1].speaker == "George")
      asked = static_cast<int>(i);
  REQUIRE(asked >= 0);
  int atGeorge = 0, atGilbert = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const GazeResult r = gazeWithSeed(run, static_cast<uint64_t>(seed));
    for (const auto& g : r.gaze.at("Alice"))
      if (g.node == "end-of-turn" && g.start >= turns[asked].start && g.start <= turns[asked].end) {
        atGeorge += g.at == "George";
        atGilbert += g.at == "Gilbert";
      }
  }
  CHECK(atGeorge > kSeeds / 4);
  CHECK(atGilbert == 0);
}

TEST_CASE("group score: behave writes every agent's gaze with the agent looked at, and the strict reader takes it") {
  for (const GroupRun* run : {&bankManager(), &pharmacy()}) {
    const Score score = readScore(run->dir / "score.json", &run->scene);
    REQUIRE(score.agents.size() == run->scene.agents.size());
    for (const auto& a : score.agents) {
      INFO(a.agent);
      CHECK(a.gaze.size() > 1);
      for (const auto& g : a.gaze) {
        const bool atAgent = g.target == "other" || g.target == "up";
        CHECK(atAgent != g.at.empty());
        CHECK(g.at != a.agent);
      }
      // Listener roles stay gesture-free: every gesture lies in a turn the agent speaks.
      for (const auto& gesture : a.gestures)
        for (const auto& w : gesture.words) CHECK(run->timeline.turns.at(w.turn).speaker == a.agent);
    }
    // A BML block for each listener that does anything in the turn, bystanders included.
    int bystanderBlocks = 0;
    for (const auto& turn : run->timeline.turns)
      for (const auto& agent : run->scene.agents)
        if (agent.name != turn.speaker && agent.name != turn.addressee)
          bystanderBlocks += std::filesystem::exists(run->dir / "bml" /
                                                     ("turn-" + fmt::format("{:02}", turn.index) + "-" + agent.name + ".xml"));
    CHECK(bystanderBlocks > 0);
  }
}

TEST_CASE("group score: the reader wants the agent looked at in a group, and one of the scene's other agents") {
  const GroupRun& run = bankManager();
  std::ifstream in(run.dir / "score.json");
  const nlohmann::json written = nlohmann::json::parse(in);
  size_t agent = 0, shift = 0;
  for (size_t i = 0; i < written["agents"].size() && !shift; ++i)
    for (size_t k = 1; k < written["agents"][i]["gaze"].size(); ++k)
      if (written["agents"][i]["gaze"][k].contains("at")) {
        agent = i, shift = k;
        break;
      }
  REQUIRE(shift > 0);
  const std::string self = written["agents"][agent]["agent"];
  auto failure = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = written;
    edit(j["agents"][agent]["gaze"][shift]);
    const auto doc = JsonDocument::parseText(j.dump(2), "score.json");
    try {
      parseScore(doc->root(), &run.scene, nullptr);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string path = "agents[" + std::to_string(agent) + "].gaze[" + std::to_string(shift) + "]";
  const std::string missing = failure([](nlohmann::json& g) { g.erase("at"); });
  CHECK(missing.find(path) != std::string::npos);
  CHECK(missing.find("expected \"at\": the agent looked at, in a scene of 3 agents") != std::string::npos);
  const std::string itself = failure([&](nlohmann::json& g) { g["at"] = self; });
  CHECK(itself.find(path + ".at") != std::string::npos);
  CHECK(itself.find("expected the name of another agent in the scene, found '" + self + "'") != std::string::npos);
  const std::string away = failure([](nlohmann::json& g) { g["target"] = "down"; });
  CHECK(away.find("expected no \"at\" for the target 'down'") != std::string::npos);
}

TEST_CASE("group gestures: a reference to a third party present brings a deictic toward where they stand") {
  for (const GroupRun* run : {&bankManager(), &pharmacy()}) {
    const Score score = readScore(run->dir / "score.json", &run->scene);
    int deictics = 0;
    for (const auto& a : score.agents)
      for (const auto& g : a.gestures) {
        if (g.type != "deictic" || !run->scene.findAgent(g.conceptName)) continue;
        const speech::Turn& turn = run->timeline.turns.at(g.words.front().turn);
        INFO(a.agent << " points at " << g.conceptName << " in turn " << turn.index << ": " << turn.text);
        ++deictics;
        // Toward a third party of the turn, on a word that refers to them.
        CHECK(turn.speaker == a.agent);
        CHECK(g.conceptName != turn.addressee);
        const auto& w = turn.phrases.at(g.words.front().phrase).words.at(g.words.front().word);
        CHECK(w.referent == g.conceptName);
        // The pointing hand is on the side where that agent stands, seen from the gesturer's facing.
        const auto& me = run->scene.agent(a.agent);
        const auto& them = run->scene.agent(g.conceptName);
        const auto centre = run->scene.facingPoint(a.agent);
        const double fx = centre[0] - me.position[0], fz = centre[2] - me.position[2];
        const double tx = them.position[0] - me.position[0], tz = them.position[2] - me.position[2];
        // The sine of their bearing, > 0 to the gesturer's left (x is the figure's left facing +z).
        const double leftness = (fz * tx - fx * tz) / (std::hypot(fx, fz) * std::hypot(tx, tz));
        const auto& key = g.trajectory.back();
        if (leftness > 0.5) CHECK(g.hands == "left");
        if (leftness < -0.5) CHECK(g.hands == "right");
        const bool ahead = std::abs(leftness) < 0.25;
        if (ahead) CHECK((key.right && key.right->lateral == "center"));
        const HandPose& pose = g.hands == "left" ? *key.left : *key.right;
        CHECK(pose.handshape == "point");
        CHECK(pose.distance == "far");
      }
    CHECK(deictics > 0);
  }
}
