#pragma once
// A rig for the motion tests: the committed jack-tall figure and handshape library, a score
// to fill, and hand-made gestures and poses.
#include "motion/agent_motion.h"
#include "motion/skeleton.h"
#include "committed_models.h"

namespace animconv::motion::test {

using behavior::Gesture;
using behavior::HandPose;

inline HandPose pose(const std::string& height, const std::string& distance, const std::string& lateral,
                     const std::string& shape = "flat") {
  HandPose p;
  p.height = height, p.distance = distance, p.lateral = lateral;
  p.fingers = "forward", p.palm = "left", p.handshape = shape;
  return p;
}

// A right-hand gesture whose preparation takes `prep` seconds from `start`.
inline Gesture gesture(const std::string& id, double start, double prep, HandPose p) {
  Gesture g;
  g.id = id, g.type = "iconic", g.hands = "right";
  g.phases = {start, start + prep, start + prep, start + prep + 0.1, start + prep + 0.2, start + prep + 0.4,
              start + prep + 0.9};
  behavior::StrokeKey k0, k1;
  k0.at = 0, k0.right = p;
  k1.at = 1, k1.right = p;
  g.trajectory = {k0, k1};
  return g;
}

struct Rig {
  Skeleton skeleton = figureSkeleton("jack-tall");
  HandshapeLibrary shapes = HandshapeLibrary::load("models/handshapes.json");
  behavior::AgentScore score;

  AgentMotion motion() const {
    AgentSetup s;
    s.skeleton = &skeleton;
    s.score = &score;
    s.handshapes = &shapes;
    s.limits = MotionLimits{};
    s.gestureSpace = behavior::loadGestureSpace("models/motion-limits.json");
    s.otherEyes = Vec3(0, 1.7, 1.2);
    s.jawDegrees = figureModel("jack-tall").jawOpeningDegrees;
    return AgentMotion(s);
  }
};

inline Vec3 wristAt(const AgentMotion& m, Side side, double t) {
  AgentFrame f = m.at(t);
  return positionOf(m.skeleton().forward(f.pose)[static_cast<size_t>(m.arm(side).wrist)]);
}

inline Vec3 goalOf(const Skeleton& sk, const HandPose& p) { return wristGoal(figureSpace(sk), p, Side::Right); }

inline void requireWithinLimits(const Skeleton& sk, const Pose& p, double t) {
  for (int j = 0; j < sk.size(); ++j) {
    const auto& lim = sk.joint(j).limits;
    if (!lim) continue;
    INFO("t = " << t << ", joint " << sk.joint(j).name);
    REQUIRE(withinRange(*lim, p.rotations[static_cast<size_t>(j)], 0.05));
  }
}

}  // namespace animconv::motion::test
