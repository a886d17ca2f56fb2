// The idioms' rules, each on the bank scene directed through the real stages (bank_run.h):
// cuts in pauses between phrases or turns and never inside a word, no short shot, the
// 180-degree rule, a gesture stroke's hands inside the frame, every kind of shot filmed, the
// viewer's preferences obeyed, and the same shots from the same scene and seed.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "animation_reading.h"
#include "bank_run.h"
#include "core/atomic_file.h"
#include "core/time.h"
#include "render/camera.h"
#include "scene/scene.h"

using namespace animconv;

namespace {

bool insideWord(const speech::Timeline& t, double time) {
  for (const auto& turn : t.turns)
    for (const auto& phrase : turn.phrases)
      for (const auto& w : phrase.words)
        if (time > w.start && time < w.end) return true;
  return false;
}

}  // namespace

TEST_CASE("every cut falls inside a pause between phrases or turns, within a frame, never inside a word", "[direction]") {
  const auto& run = test::bankRun();
  const double fps = run.shots.fps, frame = 1.0 / fps;
  REQUIRE(run.shots.shots.size() >= 6);
  for (size_t i = 1; i < run.shots.shots.size(); ++i) {
    const int64_t cut = run.shots.shots[i].first;  // frames cut-1 and cut are the two sides
    const double before = frameTime(cut - 1, fps), after = frameTime(cut, fps);
    bool inPause = false;
    for (const auto& p : run.timeline.pauses)
      inPause = inPause || (before >= p.start - frame && after <= p.end + frame);
    INFO("cut at frame " << cut << " (" << after << " s) into a " << run.shots.shots[i].kind << " shot");
    CHECK(inPause);
    CHECK_FALSE(insideWord(run.timeline, before));
    CHECK_FALSE(insideWord(run.timeline, after));
  }
}

TEST_CASE("no shot is shorter than 1.5 s, and no reaction shot shorter than 1 s", "[direction]") {
  const auto& run = test::bankRun();
  for (const auto& s : run.shots.shots) {
    const double seconds = static_cast<double>(s.frames()) / run.shots.fps;
    INFO(s.kind << " shot of frames " << s.first << " to " << s.last << ": " << seconds << " s");
    CHECK(seconds >= (s.kind == "reaction" ? 1.0 : 1.5) - 1e-9);
  }
  CHECK(run.shots.shots.front().first == 0);
  CHECK(run.shots.shots.back().last == run.shots.frameCount - 1);
}

TEST_CASE("every camera stays on one side of the line of interest (the 180-degree rule)", "[direction]") {
  const auto& run = test::bankRun();
  const scene::Scene bank = scene::loadScene("scenes/bank.json");
  // The line between the two agents, as the floor holds them.
  const glm::dvec2 a(bank.agents[0].position[0], bank.agents[0].position[2]);
  const glm::dvec2 b(bank.agents[1].position[0], bank.agents[1].position[2]);
  auto side = [&](const direction::Point& p) {
    const glm::dvec2 ab = b - a, ap = glm::dvec2(p[0], p[2]) - a;
    return (ab.x * ap.y - ab.y * ap.x) / glm::length(ab);  // signed distance from the line
  };
  const double first = side(run.shots.shots.front().position);
  CHECK(std::abs(first) > 0.2);
  for (const auto& s : run.shots.shots) {
    INFO(s.kind << " shot at frame " << s.first << ": " << side(s.position) << " m from the line");
    CHECK(side(s.position) * first > 0.04);
    // It looks across the line's side it stands on, not back over it.
    CHECK(std::abs(side(s.target)) < std::abs(side(s.position)));
  }
}

TEST_CASE("a gesture stroke's hands are inside the frame of every shot that films its gesturer", "[direction]") {
  const auto& run = test::bankRun();
  const motion::test::AnimationClip clip(run.dir / "animation.glb");
  int checked = 0;
  for (const auto& agent : run.score.agents)
    for (const auto& g : agent.gestures) {
      if (g.aborted) continue;
      const int64_t f = frameAt(g.phases.stroke, run.shots.fps);
      const direction::Shot& shot = run.shots.at(f);
      // A reaction or a shot of the other agent does not film this one's hands.
      if (!shot.subject.empty() && shot.subject != agent.agent) continue;
      for (const char* side : {"l_", "r_"}) {
        if ((g.hands == "left" && side[0] == 'r') || (g.hands == "right" && side[0] == 'l')) continue;
        for (const std::string joint : {"radiocarpal", "carpal_interphalangeal_1", "carpal_distal_interphalangeal_2",
                                        "carpal_distal_interphalangeal_3", "carpal_distal_interphalangeal_5"}) {
          const glm::dvec3 p = test::onFilm(shot, run.shots.aspect, clip.position(clip.node(agent.agent + "/" + side + joint), static_cast<int>(f)));
          INFO(agent.agent << "'s " << g.type << " stroke at frame " << f << " in a " << shot.kind << " shot: " << side
                           << joint << " at film (" << p.x << ", " << p.y << ")");
          CHECK(p.z > 0);
          CHECK(std::abs(p.x) <= 1.0);
          CHECK(std::abs(p.y) <= 1.0);
          ++checked;
        }
      }
    }
  CHECK(checked >= 20);
}

TEST_CASE("the bank is filmed with every kind of shot and returns to the wide shot", "[direction]") {
  const auto& run = test::bankRun();
  std::set<std::string> kinds;
  bool returned = false;
  for (size_t i = 0; i < run.shots.shots.size(); ++i) {
    const auto& s = run.shots.shots[i];
    kinds.insert(s.kind);
    if (i > 0) CHECK_FALSE((s.kind == run.shots.shots[i - 1].kind && s.subject == run.shots.shots[i - 1].subject));
    if (i > 0 && s.kind == "establishing") returned = true;
    if (s.kind == "over-the-shoulder" || s.kind == "closer") CHECK(s.subject == s.speaker);
    if (s.kind == "reaction") CHECK(s.subject == s.addressee);
  }
  CHECK(run.shots.shots.front().kind == "establishing");
  CHECK(kinds == std::set<std::string>{"establishing", "over-the-shoulder", "closer", "reaction"});
  CHECK(returned);
  // A reaction shot holds a listener's back-channel nod or brow raise.
  for (const auto& s : run.shots.shots) {
    if (s.kind != "reaction") continue;
    bool reacts = false;
    for (const auto& a : run.score.agents)
      if (a.agent == s.subject) {
        for (const auto& h : a.head)
          reacts = reacts || (h.node == "back-channel" && frameAt(h.start, run.shots.fps) >= s.first &&
                              frameAt(h.start, run.shots.fps) <= s.last);
        for (const auto& f : a.face)
          reacts = reacts || ((f.au == "AU1" || f.au == "AU2") && frameAt(f.start, run.shots.fps) >= s.first &&
                              frameAt(f.start, run.shots.fps) <= s.last);
      }
    INFO("reaction shot of " << s.subject << " at frames " << s.first << " to " << s.last);
    CHECK(reacts);
  }
}

TEST_CASE("the same scene and seed give the same shots.json, and the viewer's preferences are obeyed", "[direction]") {
  const auto& run = test::bankRun();
  const auto dir = test::copyOfBankRun("direction-preferences");
  REQUIRE(test::animconvIn("direct scenes/bank.json --quiet", dir).exitCode == 0);
  CHECK(readFile(dir / "shots.json") == readFile(run.dir / "shots.json"));

  const auto scene = test::sceneWithCamera(
      "scenes/bank.json", R"({"direction": "auto", "shots": ["establishing", "over-the-shoulder"], "minShot": 3})", dir);
  const auto r = test::animconvIn("direct " + scene.string() + " --quiet", dir);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const direction::ShotList shots = direction::readShots(dir / "shots.json");
  REQUIRE(shots.shots.size() >= 3);
  for (const auto& s : shots.shots) {
    INFO(s.kind << " shot at frames " << s.first << " to " << s.last);
    CHECK((s.kind == "establishing" || s.kind == "over-the-shoulder"));
    CHECK(static_cast<double>(s.frames()) / shots.fps >= 3.0 - 1e-9);
  }
  // A fixed camera is one shot for the whole clip.
  const auto fixed = test::sceneWithCamera("scenes/bank.json", R"({"direction": "fixed"})", dir);
  REQUIRE(test::animconvIn("direct " + fixed.string() + " --quiet", dir).exitCode == 0);
  const direction::ShotList one = direction::readShots(dir / "shots.json");
  REQUIRE(one.shots.size() == 1);
  CHECK(one.shots[0].kind == "fixed");
  CHECK(one.direction == "fixed");
}
