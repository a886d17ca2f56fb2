// The bank dialogue through the real stages (plan, say, speak with Festival, behave,
// animate), then animation.glb read back: every joint inside its range of motion at every
// frame (§4.5 "within the limits imposed by the arm's range of motion"), the hands at rest
// between turns, and each stroke's hand at its goal when the time allowed it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "animation_reading.h"
#include "behavior/score.h"
#include "figure/figure_model.h"
#include "figure/kinematics.h"
#include "motion/gesture_hands.h"
#include "motion/motion_limits.h"
#include "scene/scene.h"
#include "speech/timeline.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::motion;

namespace {

struct BankAnimation {
  scene::Scene scene;
  speech::Timeline timeline;
  behavior::Score score;
  std::unique_ptr<motion::test::AnimationClip> clip;
  std::map<std::string, figure::FigureModel> figures;  // by agent
};

const BankAnimation& bank() {
  static const BankAnimation run = [] {
    const auto dir = animconv::test::scratchDir("motion-bank");
    for (const char* stage : {"plan", "say", "speak", "behave", "animate"}) {
      const auto r = animconv::test::runCommand(animconv::test::animconvBinary() + " " + stage +
                                                " scenes/bank.json --quiet --out " + dir.string());
      if (r.exitCode != 0) FAIL("animconv " << stage << " failed: " << r.output);
    }
    BankAnimation b;
    b.scene = scene::loadScene("scenes/bank.json");
    b.timeline = speech::readTimeline(dir / "speech.json");
    b.score = behavior::readScore(dir / "score.json");
    b.clip = std::make_unique<motion::test::AnimationClip>(dir / "animation.glb");
    for (const auto& a : b.scene.agents)
      b.figures[a.name] = figure::loadFigureModel("models/" + a.figure.model + ".glb");
    return b;
  }();
  return run;
}

int frameNear(const motion::test::AnimationClip& clip, double t) {
  return std::clamp(static_cast<int>(std::lround(t * clip.fps())), 0, clip.frameCount() - 1);
}

// The share of its range a joint angle uses: 1 = at the limit on that side.
double fractionOfRange(double value, double lo, double hi) {
  if (value > 0) return hi > 1e-9 ? value / hi : (value < 0.05 ? 0 : 1e9);
  if (value < 0) return lo < -1e-9 ? value / lo : (value > -0.05 ? 0 : 1e9);
  return 0;
}

double angleDegrees(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))))));
}

// A beat's interval as motion performs it (beat_pulse.h): the hand dips inside it.
bool duringBeat(const behavior::AgentScore& score, double t) {
  for (const auto& g : score.gestures) {
    if (g.type != "beat" || g.aborted) continue;
    const auto& p = g.phases;
    double b0 = p.strokeStart < p.stroke ? p.strokeStart : p.stroke - 0.12;
    double b1 = p.strokeEnd > p.stroke ? p.strokeEnd : p.stroke + 0.12;
    if (t > b0 - 0.02 && t < b1 + 0.02) return true;
  }
  return false;
}

void checkRangesOfMotion(const BankAnimation& b) {
  const auto& clip = *b.clip;
  REQUIRE(clip.frameCount() > 300);
  int64_t checked = 0;
  double worst = 0;
  std::string worstJoint;
  for (const auto& [agent, fig] : b.figures)
    for (const auto& j : fig.joints) {
      const int n = clip.node(agent + "/" + j.name);
      REQUIRE(clip.animated(n));
      const glm::dquat restInverse = glm::inverse(j.restRotation);
      for (int f = 0; f < clip.frameCount(); ++f) {
        const glm::dvec3 e = figure::eulerXYZFromRotation(glm::normalize(restInverse * clip.rotation(n, f)));
        const auto& lim = *j.limits;  // the model gives every joint a range
        const std::array<std::array<double, 2>, 3> axes = {lim.x, lim.y, lim.z};
        for (int k = 0; k < 3; ++k) {
          ++checked;
          if (e[k] < axes[k][0] - 0.05 || e[k] > axes[k][1] + 0.05)
            FAIL(agent << "/" << j.name << " frame " << f << " axis " << "xyz"[k] << " = " << e[k] << " outside ["
                       << axes[k][0] << ", " << axes[k][1] << "]");
          const double used = fractionOfRange(e[k], axes[k][0], axes[k][1]);
          if (used > worst) worst = used, worstJoint = agent + "/" + j.name + " " + "xyz"[k];
        }
      }
    }
  WARN("joint angles checked: " << checked << ", largest share of a range used: " << worst << " (" << worstJoint << ")");
  CHECK(checked > 100000);
}

void checkRestBetweenTurns(const BankAnimation& b) {
  const auto& clip = *b.clip;
  REQUIRE(b.timeline.turns.size() >= 7);
  const int last = clip.frameCount() - 1;
  int checked = 0;
  double worstWrist = 0, worstFinger = 0, worstTurn = 0;
  for (const auto& [agent, fig] : b.figures)
    for (const char* side : {"l", "r"}) {
      const int wrist = clip.node(agent + "/" + side + "_radiocarpal");
      // The conversation ends with the hands at rest (the last frame is long after the last gesture).
      const glm::dvec3 rest = clip.position(wrist, last);
      const glm::dquat restTurn = rotationOf(clip.world(wrist, last));
      std::vector<int> fingers;
      for (const auto& j : fig.joints)
        if (j.name.rfind(std::string(side) + "_", 0) == 0 && j.name.find("phalangeal") != std::string::npos)
          fingers.push_back(clip.node(agent + "/" + j.name));
      REQUIRE(fingers.size() >= 14);
      for (size_t i = 1; i < b.timeline.turns.size(); ++i) {
        const double t = b.timeline.turns[i].start;
        const int f = std::clamp(static_cast<int>(std::floor(t * clip.fps())), 0, last);
        INFO(agent << " " << side << " hand at the start of turn " << i << " (" << t << " s, frame " << f << ")");
        const double d = glm::length(clip.position(wrist, f) - rest);
        worstWrist = std::max(worstWrist, d);
        CHECK(d < 0.02);
        const double turned = angleDegrees(rotationOf(clip.world(wrist, f)), restTurn);
        worstTurn = std::max(worstTurn, turned);
        CHECK(turned < 5.0);
        for (int n : fingers) {
          const double a = angleDegrees(clip.rotation(n, f), clip.rotation(n, last));
          worstFinger = std::max(worstFinger, a);
          CHECK(a < 2.0);
        }
        ++checked;
      }
    }
  WARN("hands checked at turn changes: " << checked << ", farthest wrist from rest " << worstWrist * 100
                                           << " cm, hand turned " << worstTurn << " deg, largest finger-joint difference "
                                           << worstFinger << " deg");
  CHECK(checked >= 24);
}

void checkStrokeGoals(const BankAnimation& b) {
  const auto& clip = *b.clip;
  const MotionLimits limits = loadMotionLimits("models/motion-limits.json");
  int reached = 0, muted = 0;
  double worst = 0;
  for (const auto& a : b.scene.agents) {
    const auto& score = b.score.agent(a.name);
    const FigureGestureSpace space = gestureSpaceFor(
        b.figures.at(a.name).skeleton(), behavior::loadGestureSpace("models/motion-limits.json"), a.gestureSpace);
    const glm::dmat4 placement = clip.world(clip.node(a.name), 0);
    for (Side side : {Side::Left, Side::Right}) {
      const int wrist = clip.node(a.name + "/" + sideName(side) + "_radiocarpal");
      for (const auto& g : score.gestures) {
        if (g.aborted || g.type == "beat" || !usesHand(g, side)) continue;
        const auto& ph = g.phases;
        // The hand's goals in order: the stroke's first pose by `ready`, then each key.
        double previous = ph.start;
        bool first = true;
        for (const auto& k : g.trajectory) {
          auto pose = handPoseAt(k, side);
          if (!pose) continue;
          const double t = first ? ph.ready : ph.strokeStart + std::clamp(k.at, 0.0, 1.0) * (ph.strokeEnd - ph.strokeStart);
          const double from = previous;
          previous = t, first = false;
          if (t - from < 1.0 / clip.fps() || duringBeat(score, t) || duringBeat(score, from)) continue;
          const glm::dvec3 goal = glm::dvec3(placement * glm::dvec4(wristGoal(space, *pose, side), 1.0));
          const double distance = glm::length(goal - clip.position(wrist, frameNear(clip, from)));
          const double peak = 1.875 * distance / (t - from);  // minimum-jerk peak speed (speed_limited_path.h)
          const double miss = glm::length(goal - clip.position(wrist, frameNear(clip, t)));
          INFO(a.name << " " << g.id << " " << g.conceptName << " " << sideName(side) << " key at " << t << " s: "
                      << distance * 100 << " cm in " << (t - from) << " s, missed by " << miss * 100 << " cm");
          if (peak <= 0.9 * limits.handSpeed) {
            CHECK(miss < 0.02);
            worst = std::max(worst, miss);
            ++reached;
          } else if (peak >= 1.5 * limits.handSpeed && distance > 0.06) {
            CHECK(miss > 0.02);  // muted: approached as far as the speed allows
            ++muted;
          }
        }
      }
    }
  }
  WARN("stroke keys reached: " << reached << " (farthest " << worst * 100 << " cm from the goal), muted: " << muted);
  CHECK(reached >= 6);
}

// Frame-to-frame speeds against models/motion-limits.json: the wrist never faster than the
// hands' quickest limit (restSpeed, the drop to rest), the head never faster than a gaze shift
// plus the quickest nod of the score.
void checkSpeeds(const BankAnimation& b) {
  const auto& clip = *b.clip;
  const MotionLimits limits = loadMotionLimits("models/motion-limits.json");
  for (const auto& a : b.scene.agents) {
    double nod = 0;
    for (const auto& h : b.score.agent(a.name).head) nod = std::max(nod, h.angularVelocity);
    double wristTop = 0, headTop = 0;
    const int head = clip.node(a.name + "/skullbase");
    for (int f = 0; f + 1 < clip.frameCount(); ++f) {
      for (const char* side : {"l", "r"}) {
        const int wrist = clip.node(a.name + "/" + side + "_radiocarpal");
        wristTop = std::max(wristTop, glm::length(clip.position(wrist, f + 1) - clip.position(wrist, f)) * clip.fps());
      }
      headTop = std::max(headTop, angleDegrees(rotationOf(clip.world(head, f)), rotationOf(clip.world(head, f + 1))) * clip.fps());
    }
    WARN(a.name << ": fastest wrist " << wristTop << " m/s (restSpeed " << limits.restSpeed << "), fastest head "
                << headTop << " deg/s (headAngularSpeed " << limits.headAngularSpeed << " + nods " << nod << ")");
    CHECK(wristTop <= 1.02 * std::max(limits.handSpeed, limits.restSpeed));
    CHECK(headTop <= 1.02 * (limits.headAngularSpeed + nod));
  }
}

}  // namespace

// One test case with sections, so the five stages run once per process.
TEST_CASE("bank animation through the real stages: ranges of motion, rest between turns, strokes at their goals") {
  const auto& b = bank();
  SECTION("no joint rotation at any frame leaves its range of motion") { checkRangesOfMotion(b); }
  SECTION("both hands at rest, fingers neutral, at every change of turn") { checkRestBetweenTurns(b); }
  SECTION("no wrist or head faster than the speed limits") { checkSpeeds(b); }
  SECTION("each stroke key's wrist within 2 cm of its goal when the speed limit allowed it") { checkStrokeGoals(b); }
}
