// The gaze PaT-Net (§4.7, §4.8, §4.10) on hand-made timelines: each sub-network's nodes act
// where their conditions hold, as often as the dyad model's probabilities say.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "behavior/dyad.h"
#include "behavior/gaze_net.h"
#include "bank_scene.h"
#include "synthetic_speech.h"

using namespace animconv;
using namespace animconv::behavior;

namespace {

// Every agent's table replaced by one where the pair is always in the given gaze state.
scene::Scene sceneWhereAlways(const std::string& state, double nod) {
  return test::bankScene([&](nlohmann::json& j) {
    nlohmann::json row = {{"mutual", 0}, {"holderOnly", 0}, {"otherOnly", 0}, {"neither", 0}};
    row[state] = 1;
    for (auto& a : j["agents"])
      a["gaze"] = {{"backChannelNod", nod}, {"states", {{"talking", row}, {"bothTalking", row}, {"pausing", row}}}};
  });
}

GazeResult run(const scene::Scene& s, const speech::Timeline& t) {
  return runGazeNets(s, t, DyadModel::load(s, "models/gaze-defaults.json"));
}

const GazeShift* shiftAt(const std::vector<GazeShift>& v, double time) {
  for (const auto& g : v)
    if (std::abs(g.start - time) < 1e-6) return &g;
  return nullptr;
}

int transitions(const GazeResult& r, const std::string& net, const std::string& from, const std::string& to) {
  return static_cast<int>(std::count_if(r.trace.begin(), r.trace.end(), [&](const auto& tr) {
    return tr.net == net && tr.from == from && (to.empty() || tr.to == to);
  }));
}

// A statement whose first word is not accented: a beginning of turn.
speech::Timeline longStatement() {
  using test::spelled;
  return test::makeTimeline(
      {{.speaker = "Gilbert",
        .addressee = "George",
        .phrases = {{{spelled("then", {"dh", "eh", "n"}), spelled("I", {"ay"}), spelled("can", {"k", "ae", "n"}),
                      spelled("withdraw", {"w", "ih", "dh", "d", "r", "ao"}, true)},
                     "L-H%",
                     0.3},
                    {{spelled("fifty", {"f", "ih", "f", "t", "iy"}, true), spelled("dollars", {"d", "aa", "l", "er", "z"})},
                     "L-L%"}},
        .act = "inform",
        .mood = "statement"}},
      0.2, 0.09);
}

}  // namespace

TEST_CASE("comment: the speaker looks at the listener and nods on each accent, looks up at a question's end") {
  const auto s = sceneWhereAlways("mutual", 1);
  const auto tl = test::questionAndAnswer();
  const auto r = run(s, tl);
  // George's answer: accents on yes, blank, check, each with a nod at the accented syllable.
  const auto& nods = r.head.at("George");
  int accentNods = 0;
  for (const auto& phrase : tl.turns[1].phrases)
    for (const auto& w : phrase.words)
      if (w.accent) {
        auto it = std::find_if(nods.begin(), nods.end(), [&](const auto& n) { return n.start == w.syllables[0].start; });
        REQUIRE(it != nods.end());
        CHECK(it->node == "accent");
        ++accentNods;
      }
  CHECK(accentNods == 3);
  // Gilbert's question ends with a look up, at its last syllable, by the question node.
  const auto& last = tl.turns[0].phrases.back().words.back().syllables.back();
  const GazeShift* up = shiftAt(r.gaze.at("Gilbert"), last.start);
  REQUIRE(up);
  CHECK(up->target == "up");
  CHECK(up->node == "question");
  CHECK(up->point[1] > 1.6);   // above the other's eyes
}

TEST_CASE("feedback: within-turn signal, back-channel after 0.2 s, nod smaller than an accent nod") {
  const auto s = sceneWhereAlways("mutual", 1);
  const auto tl = test::questionAndAnswer();
  const auto r = run(s, tl);
  const auto& pause = tl.pauses[1];
  REQUIRE(pause.kind == "phrase");
  // Gilbert, the listener, nods back 0.2 s after George's within-turn gaze.
  std::vector<HeadMove> gilbert;
  for (const auto& m : r.head.at("Gilbert"))
    if (m.node == "back-channel") gilbert.push_back(m);
  REQUIRE(gilbert.size() == 1);
  CHECK(gilbert[0].start == Approx(pause.start + kBackChannelDelay).margin(0.011));
  const auto& george = r.head.at("George");
  REQUIRE(!george.empty());
  CHECK(george[0].angleDegrees > gilbert[0].angleDegrees);   // §4.10
  CHECK(gilbert[0].cycles > george[0].cycles);
  CHECK(transitions(r, "feedback-net:George", "within-turn", "speaker-signals") == 1);
  CHECK(transitions(r, "feedback-net:Gilbert", "await-signal", "back-channel") == 1);
}

TEST_CASE("planning: beginning of turn looks away, a short turn brings mutual gaze") {
  const auto never = sceneWhereAlways("neither", 0);
  const auto tl = longStatement();
  REQUIRE(tl.turns[0].end - tl.turns[0].start > kShortTurn);
  const auto r = run(never, tl);
  const GazeShift* away = shiftAt(r.gaze.at("Gilbert"), tl.turns[0].start);
  REQUIRE(away);
  CHECK(away->node == "beginning-of-turn");
  CHECK(away->target.rfind("away-", 0) == 0);
  CHECK(r.head.at("Gilbert").empty());   // no accent is acted on when the speaker never looks
  // The question is short: both agents look at each other from its first phoneme.
  const auto always = sceneWhereAlways("mutual", 0);
  const auto qa = test::questionAndAnswer();
  REQUIRE(qa.turns[0].end - qa.turns[0].start < kShortTurn);
  const auto q = run(always, qa);
  CHECK(transitions(q, "gaze-net:Gilbert", "short-turn", "speaker-gazes-at-listener") == 1);
  CHECK(transitions(q, "gaze-net:George", "short-turn", "listener-gazes-at-speaker") == 1);
}

TEST_CASE("gaze targets are points, and a gaze holds until changed") {
  const auto s = test::bankScene();
  const auto r = run(s, longStatement());
  for (const auto& [agent, shifts] : r.gaze) {
    REQUIRE(!shifts.empty());
    CHECK(shifts.front().node == "initial");
    for (size_t i = 1; i < shifts.size(); ++i) {
      CHECK(shifts[i].target != shifts[i - 1].target);   // a shift only when the target changes
      CHECK(shifts[i].start >= shifts[i - 1].start);
      CHECK(shifts[i].duration > 0);
    }
  }
  const auto& other = s.agent("George").position;
  const auto& first = r.gaze.at("Gilbert").front();
  CHECK(first.point[0] == other[0]);
  CHECK(first.point[1] == Approx(1.6));
}

TEST_CASE("the gaze nets are deterministic and their trace names the nodes") {
  const auto s = test::bankScene();
  const auto tl = test::questionAndAnswer();
  const auto a = run(s, tl), b = run(s, tl);
  CHECK(nlohmann::json(a.gaze) == nlohmann::json(b.gaze));
  CHECK(nlohmann::json(a.head) == nlohmann::json(b.head));
  CHECK(a.trace.size() == b.trace.size());
  CHECK(transitions(a, "gaze-net:Gilbert", "root", "planning") == 1);
  CHECK(transitions(a, "gaze-net:George", "root", "feedback") == 1);
  CHECK(transitions(a, "gaze-net:Gilbert", "root", "turn-change") == 2);
}

TEST_CASE("over 500 seeds the gaze nodes act as often as the dyad model says") {
  const auto tl = test::questionAndAnswer();
  const auto base = test::bankScene();
  const auto model = DyadModel::load(base, "models/gaze-defaults.json");
  const auto george = model.nodeProbabilities("George");
  int accents = 0, accentActs = 0, pauses = 0, signals = 0, signalled = 0, lookedBack = 0, unsignalled = 0,
      lookedBackUnsignalled = 0;
  for (uint64_t seed = 1; seed <= 500; ++seed) {
    scene::Scene s = base;
    s.seed = seed;
    const auto r = runGazeNets(s, tl, model);
    accents += transitions(r, "gaze-net:George", "accent", "");
    accentActs += transitions(r, "gaze-net:George", "accent", "speaker-gazes-at-listener-and-nods");
    pauses += transitions(r, "feedback-net:George", "within-turn", "");
    signals += transitions(r, "feedback-net:George", "within-turn", "speaker-signals");
    signalled += transitions(r, "feedback-net:Gilbert", "back-channel", "");
    lookedBack += transitions(r, "feedback-net:Gilbert", "back-channel", "listener-looks-back");
    unsignalled += transitions(r, "feedback-net:Gilbert", "back-channel-unsignalled", "");
    lookedBackUnsignalled += transitions(r, "feedback-net:Gilbert", "back-channel-unsignalled", "listener-looks-back");
  }
  REQUIRE(accents == 1500);
  REQUIRE(pauses == 500);
  REQUIRE(signalled + unsignalled == 500);
  // Tolerances of 4 standard deviations of the frequency.
  auto tolerance = [](double p, int n) { return 4 * std::sqrt(p * (1 - p) / n) + 1e-9; };
  CHECK(std::abs(double(accentActs) / accents - george.accent) < tolerance(george.accent, accents));
  CHECK(std::abs(double(signals) / pauses - george.withinTurn) < tolerance(george.withinTurn, pauses));
  CHECK(std::abs(double(lookedBack) / signalled - george.backChannel) < tolerance(george.backChannel, signalled));
  CHECK(std::abs(double(lookedBackUnsignalled) / unsignalled - george.backChannelUnsignalled) <
        tolerance(george.backChannelUnsignalled, unsignalled));
  // The listener reacts to the speaker: a back-channel is rarer without a signal.
  CHECK(double(lookedBackUnsignalled) / unsignalled < double(lookedBack) / signalled);
}

TEST_CASE("over 500 seeds the speaker nods on accents and looks up at a question's end as often as the dyad model says") {
  const auto tl = test::questionAndAnswer();
  const auto base = test::bankScene();
  const auto model = DyadModel::load(base, "models/gaze-defaults.json");
  const auto george = model.nodeProbabilities("George");    // George holds the floor: his answer
  const auto gilbert = model.nodeProbabilities("Gilbert");  // Gilbert holds it: his question
  const auto& question = tl.turns[0];
  const double end = question.phrases.back().words.back().syllables.back().start;
  int accents = 0, nods = 0, questions = 0, lookUps = 0, listenerLooks = 0;
  for (uint64_t seed = 1; seed <= 500; ++seed) {
    scene::Scene s = base;
    s.seed = seed;
    const auto r = runGazeNets(s, tl, model);
    // The nods themselves, in the head track: one per accented word the accent node acted on.
    for (const auto& phrase : tl.turns[1].phrases)
      for (const auto& w : phrase.words) {
        if (!w.accent) continue;
        ++accents;
        const auto& head = r.head.at("George");
        nods += std::count_if(head.begin(), head.end(), [&](const HeadMove& h) {
          return h.node == "accent" && h.start >= w.start && h.start < w.end && h.angleDegrees == 10;
        });
      }
    ++questions;
    lookUps += shiftAt(r.gaze.at("Gilbert"), end) && shiftAt(r.gaze.at("Gilbert"), end)->target == "up";
    listenerLooks += transitions(r, "gaze-net:George", "question", "listener-gazes-at-speaker");
  }
  REQUIRE(accents == 1500);
  auto tolerance = [](double p, int n) { return 4 * std::sqrt(p * (1 - p) / n) + 1e-9; };
  INFO("accent nods " << nods << "/" << accents << " (p " << george.accent << "), look ups " << lookUps << "/"
                      << questions << " (p " << gilbert.question << "), listener looks " << listenerLooks
                      << " (p " << gilbert.questionListener << ")");
  CHECK(std::abs(double(nods) / accents - george.accent) < tolerance(george.accent, accents));
  CHECK(std::abs(double(lookUps) / questions - gilbert.question) < tolerance(gilbert.question, questions));
  CHECK(std::abs(double(listenerLooks) / questions - gilbert.questionListener) <
        tolerance(gilbert.questionListener, questions));
}
