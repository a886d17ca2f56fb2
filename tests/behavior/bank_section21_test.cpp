// The paper's §2.1 paragraph on the bank scene, through the real stages: plan, say, speak
// (Festival) and behave, run once per test process. Every behaviour of the paragraph must
// come out of the face and gaze rules on that speech with the scene's seed (scenes/README.md
// says why that seed). The BML blocks and the gaze net's trace are checked on the same run.
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bank_fragment.h"
#include "behavior/bml.h"
#include "behavior/score.h"
#include "core/atomic_file.h"
#include "speech/timeline.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::behavior;
namespace fragment = animconv::test::fragment;

namespace {

struct BankRun {
  std::filesystem::path dir;
  speech::Timeline timeline;
  Score score;
  fragment::Fragment fragment;
};

void runStages(const std::vector<std::string>& stages, const std::filesystem::path& scene,
               const std::filesystem::path& dir, const std::string& options = "") {
  for (const auto& stage : stages) {
    const auto r = test::runCommand(test::animconvBinary() + " " + stage + " " + scene.string() + " --quiet " +
                                    options + " --out " + dir.string());
    if (r.exitCode != 0) FAIL("animconv " << stage << " failed: " << r.output);
  }
}

// The four stages once for every test case of this process.
const BankRun& bankRun() {
  static const BankRun run = [] {
    const auto dir = test::scratchDir("face-bank");
    runStages({"plan", "say", "speak", "behave"}, "scenes/bank.json", dir, "--trace");
    BankRun r{dir, speech::readTimeline(dir / "speech.json"), readScore(dir / "score.json"), {}};
    r.fragment = fragment::findFragment(r.timeline, "Gilbert", "George");
    return r;
  }();
  return run;
}

std::string joined(const fragment::Failures& f) {
  std::string s;
  for (const auto& x : f) s += "\n  " + x;
  return s;
}

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("bank: each behaviour of the paper's section 2.1 paragraph comes out of the rules") {
  const auto& run = bankRun();
  const auto& f = run.fragment;
  // The fragment as the planner made it: three questions by Gilbert, three yes-answers and
  // the acceptance by George.
  REQUIRE(f.questions.size() == 3);
  REQUIRE(f.affirmations.size() == 4);
  REQUIRE(f.affirmatives.size() == 4);
  REQUIRE(run.timeline.turns[f.affirmatives.back()].act == "accept");

  SECTION("George nods and raises his brows (AU1+AU2) on each yes and on all right") {
    const auto failures = fragment::affirmationSignals(f, run.timeline, run.score);
    INFO(joined(failures));
    CHECK(failures.empty());
    // The nod is the speaker's accent nod (§4.7 comment: accent), the larger one (§4.10).
    const auto& george = run.score.agent("George");
    for (const auto& a : f.affirmations) {
      const auto& w = run.timeline.turns[a.turn].phrases[a.phrase].words[a.last];
      for (const auto& h : george.head)
        if (h.start >= run.timeline.turns[a.turn].start && h.start < w.end) {
          CHECK(h.node == "accent");
          CHECK(h.angleDegrees == Approx(10));
        }
    }
  }

  SECTION("Gilbert and George look at each other while Gilbert asks each question") {
    const auto failures = fragment::mutualGazeDuringQuestions(f, run.timeline, run.score, 0.5);
    INFO(joined(failures));
    CHECK(failures.empty());
  }

  SECTION("at the end of each question Gilbert looks up slightly and raises his brows") {
    const auto failures = fragment::questionEnds(f, run.timeline, run.score);
    INFO(joined(failures));
    CHECK(failures.empty());
    for (const auto& g : run.score.agent("Gilbert").gaze)
      if (g.node == "question") {
        CHECK(g.target == "up");
        CHECK(g.duration < 0.3);                     // a slight, quick move
        CHECK(g.point[1] > 1.6);                     // above George's eyes
        CHECK(g.point[1] < 2.0);
      }
  }

  SECTION("the speaker blinks (AU45) in the pause after each affirmative statement") {
    const auto failures = fragment::blinksAfterAffirmatives(f, run.timeline, run.score);
    INFO(joined(failures));
    CHECK(failures.empty());
  }

  SECTION("accented words carry the speaker's brow raise and nod as the net's probabilities allow") {
    // Gilbert's browRaiseOnAccent is 1 (the persuasive speaker of §4.9): every accent.
    const auto failures = fragment::accentSignals(f, run.timeline, run.score, 1.0, 2);
    INFO(joined(failures));
    CHECK(failures.empty());
  }
}

TEST_CASE("bank: animconv behave writes the face, gaze and head in the BML blocks and the gaze net's trace") {
  const auto& run = bankRun();
  const auto& t = run.timeline;
  std::string all;
  for (const auto& entry : std::filesystem::directory_iterator(run.dir / "bml")) {
    const auto r = test::runCommand("xmllint --noout " + entry.path().string());
    INFO(entry.path() << ": " << r.output);
    CHECK(r.exitCode == 0);
    all += readFile(entry.path());
  }
  // Every facial action, gaze shift and head move of the score is in one block (AU1 with its
  // AU2 partner as one RAISE_BROWS faceLexeme, AU4 as LOWER_BROWS).
  size_t lexemes = 0, facs = 0, gaze = 0, head = 0;
  for (const auto& a : run.score.agents) {
    for (const auto& x : a.face) {
      if (x.group != "emblem" && (x.au == "AU1" || x.au == "AU4")) ++lexemes;
      else if (x.group == "emblem" || x.au != "AU2") ++facs;
    }
    gaze += a.gaze.size();
    head += a.head.size();
  }
  CHECK(occurrences(all, "<faceLexeme ") == lexemes);
  CHECK(occurrences(all, "<faceFacs ") == facs);
  CHECK(occurrences(all, "<gaze ") == gaze);
  CHECK(occurrences(all, "<head ") == head);
  CHECK(occurrences(all, "<faceFacs ") >= 8);
  CHECK(occurrences(all, "lexeme=\"NOD\"") == head);

  // George's "yes" of turn 2 in its block: the nod, the brow raise, the blink in the pause,
  // with start, attackPeak, relax and end in seconds from the block's start.
  const auto& yes = run.fragment.affirmations.front();
  const auto& turn = t.turns[yes.turn];
  const auto& word = turn.phrases[0].words[0];
  const std::string block = readFile(run.dir / "bml" / fmt::format("turn-{:02}.xml", yes.turn));
  const auto& george = run.score.agent("George");
  const HeadMove* nod = nullptr;
  for (const auto& h : george.head)
    if (h.start >= word.start && h.start < word.end) nod = &h;
  REQUIRE(nod);
  const double cycle = (nod->end - nod->start) / nod->cycles;
  CHECK(block.find(fmt::format("lexeme=\"NOD\" repetition=\"{}\"", nod->cycles)) != std::string::npos);
  CHECK(block.find(fmt::format("start=\"{}\" attackPeak=\"{}\" relax=\"{}\" end=\"{}\" animconv:angle=\"{:.1f}\"",
                               bmlTime(nod->start - turn.start), bmlTime(nod->start + 0.5 * cycle - turn.start),
                               bmlTime(nod->end - 0.5 * cycle - turn.start), bmlTime(nod->end - turn.start),
                               nod->angleDegrees)) != std::string::npos);
  CHECK(block.find("lexeme=\"RAISE_BROWS\" amount=\"0.80\" start=\"" + bmlTime(word.start - turn.start) + "\"") !=
        std::string::npos);
  for (const auto& x : george.face)
    if (x.au == "AU45" && x.group == "punctuator" && x.start >= word.end && x.start < turn.end) {
      CHECK(block.find("au=\"45\" amount=\"1.00\" start=\"" + bmlTime(x.start - turn.start) + "\" attackPeak=\"" +
                       bmlTime(x.attackPeak - turn.start) + "\" relax=\"" + bmlTime(x.relax - turn.start) +
                       "\" end=\"" + bmlTime(x.end - turn.start) + "\"") != std::string::npos);
      break;
    }

  // Gilbert's look up at the end of his first question: a gaze at George offset up.
  const auto& question = t.turns[run.fragment.questions.front()];
  const GazeShift* up = nullptr;
  for (const auto& g : run.score.agent("Gilbert").gaze)
    if (g.node == "question" && g.start >= question.start && g.start < question.end) up = &g;
  REQUIRE(up);
  const std::string qblock = readFile(run.dir / "bml" / fmt::format("turn-{:02}.xml", question.index));
  CHECK(qblock.find("target=\"George\" influence=\"HEAD\" start=\"" + bmlTime(up->start - question.start) +
                    "\" ready=\"" + bmlTime(up->start + up->duration - question.start) + "\"") != std::string::npos);
  CHECK(qblock.find("offsetDirection=\"UP\"") != std::string::npos);
  // The listener's behaviour goes in a block of its own for the turn.
  bool listenerBlock = false;
  for (const auto& tr : t.turns)
    listenerBlock |= std::filesystem::exists(run.dir / "bml" / fmt::format("turn-{:02}-{}.xml", tr.index, tr.addressee));
  CHECK(listenerBlock);

  // --trace: the gaze nets' transitions, one line each, naming the nodes and the draws.
  const std::string trace = readFile(run.dir / "trace" / "gaze.tsv");
  CHECK(trace.rfind("time\tnet\tfrom\tto\twhy\n", 0) == 0);
  CHECK(trace.find(fmt::format("{:.4f}\tgaze-net:Gilbert#0\tquestion\tspeaker-looks-up\tperform", up->start)) !=
        std::string::npos);
  CHECK(trace.find(fmt::format("{:.4f}\tgaze-net:George#1\taccent\tspeaker-gazes-at-listener-and-nods\tperform",
                               nod->start)) != std::string::npos);
  CHECK(trace.find("\tturn-change\t") != std::string::npos);
  CHECK(trace.find("feedback-net:") != std::string::npos);
}

TEST_CASE("bank: a change of George's personality shows in score.json as documented, through animconv behave") {
  const auto& run = bankRun();
  const auto base = nlohmann::json::parse(readFile("scenes/bank.json"));
  // George as a persuasive, emphatic, blinking speaker, and as a reserved one.
  auto variant = [&](const std::string& name, double brows, double nods, double blinks) {
    const auto dir = test::scratchDir("face-bank-" + name);
    std::filesystem::copy_file(run.dir / "speech.json", dir / "speech.json");
    nlohmann::json j = base;
    auto& p = j["agents"][1]["personality"];
    REQUIRE(j["agents"][1]["name"] == "George");
    p["browRaiseOnAccent"] = brows;
    p["nodAmplitude"] = nods;
    p["blinkRate"] = blinks;
    writeFileAtomic(dir / "bank.json", j.dump(2));
    runStages({"behave"}, dir / "bank.json", dir);
    return readScore(dir / "score.json").agent("George");
  };
  const AgentScore persuasive = variant("persuasive", 1.0, 2.0, 40);
  const AgentScore reserved = variant("reserved", 0.0, 0.5, 0);
  const AgentScore& george = run.score.agent("George");

  auto count = [](const AgentScore& a, const std::string& au, const std::string& group, const std::string& reason) {
    return std::count_if(a.face.begin(), a.face.end(), [&](const FacialAction& x) {
      return x.au == au && x.group == group && x.reason.rfind(reason, 0) == 0;
    });
  };
  int accents = 0;
  for (const auto& turn : run.timeline.turns)
    for (const auto& phrase : turn.phrases)
      for (size_t w = 0; w < phrase.words.size(); ++w)
        if (turn.speaker == "George" && phrase.words[w].accent &&
            !(phrase.boundary == "H-H%" && &phrase == &turn.phrases.back() && w + 1 == phrase.words.size()))
          ++accents;
  REQUIRE(accents >= 8);
  // browRaiseOnAccent: 1 raises the brows on every accent, 0 on none; a question's end is
  // marked whatever the parameter (§2.1).
  const auto raised = count(george, "AU1", "conversational-signal", "accent");
  INFO("George's accents " << accents << ", raised with 0.6: " << raised);
  CHECK(count(persuasive, "AU1", "conversational-signal", "accent") == accents);
  CHECK(count(persuasive, "AU2", "conversational-signal", "accent") == accents);
  CHECK(raised <= accents);
  CHECK(raised > 0);
  CHECK(count(reserved, "AU1", "conversational-signal", "accent") == 0);
  CHECK(count(reserved, "AU1", "conversational-signal", "end of question") ==
        count(george, "AU1", "conversational-signal", "end of question"));
  // nodAmplitude scales every nod's angle (§4.10: accent 10°, back-channel 5° at 1); the
  // nets' choices are the same.
  auto nominal = [](const HeadMove& h) { return h.node == "accent" ? 10.0 : 5.0; };
  REQUIRE(persuasive.head.size() == george.head.size());
  for (size_t i = 0; i < george.head.size(); ++i) {
    CHECK(persuasive.head[i].start == george.head[i].start);
    CHECK(george.head[i].angleDegrees == Approx(nominal(george.head[i])));
    CHECK(persuasive.head[i].angleDegrees == Approx(2 * george.head[i].angleDegrees));
  }
  REQUIRE_FALSE(reserved.head.empty());
  for (const auto& h : reserved.head) CHECK(h.angleDegrees == Approx(0.5 * nominal(h)));
  // blinkRate: manipulator blinks per minute; the punctuators stay where the pauses are.
  const auto manipulators = [&](const AgentScore& a) { return count(a, "AU45", "manipulator", ""); };
  const double minutes = run.timeline.duration / 60;
  INFO("manipulator blinks: base " << manipulators(george) << ", persuasive " << manipulators(persuasive));
  CHECK(manipulators(persuasive) > manipulators(george));
  CHECK(manipulators(persuasive) <= 40 * minutes * 1.7);
  CHECK(manipulators(reserved) == 0);
  CHECK(count(persuasive, "AU45", "punctuator", "") == count(george, "AU45", "punctuator", ""));
  CHECK(count(reserved, "AU45", "punctuator", "") == count(george, "AU45", "punctuator", ""));
}
