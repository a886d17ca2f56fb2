// Gesture phases as motion on the committed figure (§4.4, §4.5): goals reached when time
// allows and muted when it does not, rest between gestures, co-articulation, beats,
// gaze and nods, and every joint inside its range of motion.
#include <catch2/catch.hpp>

#include "motion/agent_motion.h"
#include "motion/skeleton.h"
#include "motion_rig.h"

using namespace animconv;
using namespace animconv::motion;
using namespace animconv::motion::test;
using behavior::Gesture;
using behavior::HandPose;

TEST_CASE("a hand reaches its stroke goal when time allows and falls short when it does not") {
  Rig rig;
  HandPose target = pose("chest", "forward", "right");
  Vec3 goal = goalOf(rig.skeleton, target);

  rig.score.gestures = {gesture("g-1", 0.5, 0.7, target)};
  AgentMotion slow = rig.motion();
  double stroke = rig.score.gestures[0].phases.stroke;
  CHECK(glm::length(wristAt(slow, Side::Right, stroke) - goal) < 0.02);

  // The same goal with 80 ms to get there: muted, the hand moves at most at its top speed.
  rig.score.gestures = {gesture("g-1", 0.5, 0.08, target)};
  AgentMotion fast = rig.motion();
  const auto& ph = rig.score.gestures[0].phases;
  double miss = glm::length(wristAt(fast, Side::Right, ph.strokeStart) - goal);
  CHECK(miss > 0.1);
  double top = 0;
  for (double t = ph.start; t < ph.end; t += 0.005)
    top = std::max(top, glm::length(fast.wristTarget(Side::Right, t + 0.005) - fast.wristTarget(Side::Right, t)) / 0.005);
  CHECK(top <= MotionLimits{}.handSpeed * 1.02);
}

TEST_CASE("the hands rest between gestures and co-articulated gestures skip the rest") {
  Rig rig;
  Gesture a = gesture("g-1", 0.2, 0.5, pose("chest", "forward", "right"));
  Gesture b = gesture("g-2", 3.0, 0.5, pose("abdomen", "slightly-forward", "center"));
  rig.score.gestures = {a, b};
  AgentMotion apart = rig.motion();
  Vec3 rest = apart.rest(Side::Right).wrist;
  double between = 0.5 * (a.phases.end + b.phases.start);
  CHECK(glm::length(wristAt(apart, Side::Right, between) - rest) < 0.01);
  CHECK(glm::length(wristAt(apart, Side::Right, 0.0) - rest) < 0.01);
  CHECK(glm::length(wristAt(apart, Side::Right, b.phases.end + 0.5) - rest) < 0.01);

  // Co-articulated: from the first stroke straight into the second, never down to rest.
  a.coarticulated = true;
  b = gesture("g-2", a.phases.relax + 0.2, 0.4, pose("abdomen", "slightly-forward", "center"));
  rig.score.gestures = {a, b};
  AgentMotion joined = rig.motion();
  for (double t = a.phases.stroke; t < b.phases.stroke; t += 0.05)
    CHECK(glm::length(wristAt(joined, Side::Right, t) - rest) > 0.1);
}

TEST_CASE("a relaxation too short for the speed limit drops the hand to rest late, never stopping in mid-air") {
  Rig rig;
  Gesture g = gesture("g-1", 0.5, 0.5, pose("chest", "forward", "right"));
  g.phases.end = g.phases.relax + 0.2;
  rig.score.gestures = {g};
  AgentMotion m = rig.motion();
  const MotionLimits limits;
  const Vec3 rest = m.rest(Side::Right).wrist;
  const double d = glm::length(m.wristTarget(Side::Right, g.phases.relax) - rest);
  const double needed = kMinimumJerkPeak * d / limits.restSpeed;
  REQUIRE(needed > 0.2);  // more than the score gives: the drop ends late
  double previous = d, top = 0;
  for (double t = g.phases.relax + 0.01; t < g.phases.relax + needed - 0.01; t += 0.01) {
    const Vec3 w = m.wristTarget(Side::Right, t);
    const double left = glm::length(w - rest);
    CHECK(left < previous - 1e-4);  // always on its way down
    top = std::max(top, (previous - left) / 0.01);
    previous = left;
  }
  CHECK(top <= limits.restSpeed * 1.02);
  CHECK(glm::length(m.wristTarget(Side::Right, g.phases.relax + needed) - rest) < 1e-6);
  CHECK(glm::length(wristAt(m, Side::Right, g.phases.relax + needed + 0.05) - rest) < 0.01);
}

TEST_CASE("a beat dips the hand and its wrist") {
  Rig rig;
  Gesture g = gesture("g-1", 0.2, 0.5, pose("chest", "forward", "right"));
  rig.score.gestures = {g};
  AgentMotion plain = rig.motion();
  Gesture beat;
  beat.id = "g-2", beat.type = "beat", beat.hands = "right", beat.superimposedOn = "g-1";
  beat.phases.strokeStart = g.phases.stroke - 0.05, beat.phases.stroke = g.phases.stroke + 0.05;
  beat.phases.strokeEnd = g.phases.stroke + 0.15;
  rig.score.gestures = {g, beat};
  AgentMotion beating = rig.motion();
  double t = beat.phases.stroke;
  CHECK(wristAt(beating, Side::Right, t).y < wristAt(plain, Side::Right, t).y - 0.015);
  CHECK(glm::length(wristAt(beating, Side::Right, beat.phases.strokeEnd + 0.01) -
                    wristAt(plain, Side::Right, beat.phases.strokeEnd + 0.01)) < 0.002);
}

TEST_CASE("gaze turns the head and the eyes onto the point, and nods pitch the neck") {
  Rig rig;
  behavior::GazeShift shift;
  shift.start = 1.0, shift.duration = 0.4, shift.target = "away-left";
  shift.point = {1.0, 1.9, 1.0};
  rig.score.gaze = {shift};
  behavior::HeadMove nod;
  nod.start = 3.0, nod.end = 3.5, nod.cycles = 1, nod.angleDegrees = 10, nod.angularVelocity = 60;
  rig.score.head = {nod};
  AgentMotion m = rig.motion();
  const Skeleton& sk = m.skeleton();
  AgentFrame f = m.at(2.0);
  auto world = sk.forward(f.pose);
  for (const char* eye : {"l_eyeball_joint", "r_eyeball_joint"}) {
    const Mat4& w = world[static_cast<size_t>(sk.index(eye))];
    Vec3 look = rotationOf(w) * Vec3(0, 0, 1);
    Vec3 want = glm::normalize(Vec3(1.0, 1.9, 1.0) - positionOf(w));
    CHECK(glm::dot(look, want) > std::cos(glm::radians(3.0)));
  }
  // Before the shift the agent looks at the other agent, straight ahead.
  AgentFrame before = m.at(0.5);
  CHECK(std::abs(eulerXYZFromRotation(before.pose.rotations[static_cast<size_t>(sk.index("skullbase"))]).y) < 2);
  // Mid-nod the head is pitched down (+x) by part of the angle.
  double still = eulerXYZFromRotation(m.at(2.9).pose.rotations[static_cast<size_t>(sk.index("skullbase"))]).x;
  double mid = eulerXYZFromRotation(m.at(3.0 + 10.0 / 60.0).pose.rotations[static_cast<size_t>(sk.index("skullbase"))]).x;
  CHECK(mid - still > 4);
}

TEST_CASE("no joint leaves its range of motion through a busy conversation") {
  Rig rig;
  std::vector<HandPose> poses = {pose("head", "far", "far-left", "point"), pose("lap", "touching", "far-right", "fist"),
                                 pose("shoulder", "close", "center", "pen"), pose("belt", "far", "left", "cupped"),
                                 pose("chest", "slightly-forward", "far-right", "spread")};
  double t = 0.2;
  for (size_t i = 0; i < poses.size(); ++i) {
    Gesture g = gesture("g-" + std::to_string(i), t, 0.3, poses[i]);
    g.hands = i % 2 ? "both" : "right";
    g.trajectory[1].right->palm = "up";
    g.trajectory[1].right->fingers = "left-up";
    g.coarticulated = i == 1;
    rig.score.gestures.push_back(g);
    t = g.phases.relax + 0.1;
  }
  behavior::FacialAction blink;
  blink.au = "AU45", blink.start = 1.0, blink.attackPeak = 1.05, blink.relax = 1.1, blink.end = 1.2;
  rig.score.face = {blink};
  behavior::LipKey k;
  k.time = 1.5, k.viseme = "D", k.weights = {{"D", 1.0}};
  rig.score.lips = {k};
  behavior::GazeShift up;
  up.start = 0.5, up.duration = 0.3, up.point = {0.3, 3.0, 0.5};
  rig.score.gaze = {up};
  behavior::HeadMove nod;
  nod.start = 2.0, nod.end = 3.0, nod.cycles = 2, nod.angleDegrees = 15, nod.angularVelocity = 90;
  rig.score.head = {nod};
  AgentMotion m = rig.motion();
  for (double s = 0; s < t + 1.0; s += 1.0 / 30) requireWithinLimits(m.skeleton(), m.at(s).pose, s);
  AgentFrame blinkFrame = m.at(1.1);
  CHECK(blinkFrame.weights["AU45"] == Approx(1.0));
  CHECK(eulerXYZFromRotation(blinkFrame.pose.rotations[static_cast<size_t>(m.skeleton().index("l_eyelid_joint"))]).x > 30);
  AgentFrame open = m.at(1.5);
  CHECK(open.weights["viseme_D"] == Approx(1.0));
  CHECK(eulerXYZFromRotation(open.pose.rotations[static_cast<size_t>(m.skeleton().index("temporomandibular"))]).x > 5);
}

TEST_CASE("a still figure breathes") {
  Rig rig;
  AgentMotion m = rig.motion();
  int vt10 = m.skeleton().index("vt10");
  double a = eulerXYZFromRotation(m.at(0.0).pose.rotations[static_cast<size_t>(vt10)]).x;
  double b = eulerXYZFromRotation(m.at(2.0).pose.rotations[static_cast<size_t>(vt10)]).x;
  CHECK(std::abs(a - b) > 0.1);
  CHECK(std::abs(a - b) < 2.0);
}
