#pragma once
// One agent's motion over the conversation: the score's gestures, gaze, head moves, face
// and lips, and the breathing idle, combined into a pose and morph weights at any time.
#include <map>
#include <memory>
#include <string>

#include "behavior/score.h"
#include "motion/arm_ik.h"
#include "motion/breathing.h"
#include "motion/face_motion.h"
#include "motion/gaze_motion.h"
#include "motion/gesture_motion.h"

namespace animconv::motion {

// Where the figure stands: its frame (facing +z) turned about y and moved on the floor.
struct Placement {
  Vec3 position{0};
  double yawDegrees = 0;
  Vec3 toFigure(const Vec3& world) const;
  Vec3 toWorld(const Vec3& figure) const;
};

// The figure's yaw that faces from `from` toward `to` on the floor.
double facingYawDegrees(const Vec3& from, const Vec3& to);

struct AgentSetup {
  const Skeleton* skeleton = nullptr;
  const behavior::AgentScore* score = nullptr;
  const HandshapeLibrary* handshapes = nullptr;
  std::map<std::string, double> jawDegrees;     // target -> jaw opening (face_motion.h)
  MotionLimits limits;
  behavior::GestureSpace gestureSpace;          // models/motion-limits.json, as behave reads it
  double gestureScale = 1.0;                    // the agent's gestureSpace
  Placement placement;
  Vec3 otherEyes{0, 1.6, 0};   // world: the eyes of the agent looked at first (animate.cpp firstLookedAt)
  double breathingPhase = 0;
};

struct AgentFrame {
  Pose pose;
  MorphWeights weights;
};

class AgentMotion {
 public:
  explicit AgentMotion(AgentSetup setup);

  AgentFrame at(double t) const;
  // The wrist a hand's channels aim at (figure frame) at t, before the arm's limits.
  Vec3 wristTarget(Side side, double t) const;
  const HandMotion& hand(Side side) const { return side == Side::Left ? *left_ : *right_; }
  const ArmChain& arm(Side side) const { return side == Side::Left ? leftArm_ : rightArm_; }
  const HandRest& rest(Side side) const { return side == Side::Left ? leftRest_ : rightRest_; }
  const Skeleton& skeleton() const { return *setup_.skeleton; }
  const Placement& placement() const { return setup_.placement; }

 private:
  HandRest restFor(const ArmChain& arm) const;
  void applyArm(const HandMotion& hand, const ArmChain& arm, double t, Pose& pose) const;

  AgentSetup setup_;
  FigureGestureSpace space_;
  ArmChain leftArm_, rightArm_;
  HandRest leftRest_, rightRest_;
  std::unique_ptr<HandMotion> left_, right_;
  std::unique_ptr<GazeMotion> gaze_;
  std::unique_ptr<FaceMotion> face_;
  Breathing breathing_;
};

// The eyes' midpoint at rest, figure frame.
Vec3 eyeCentre(const Skeleton& skeleton);

}  // namespace animconv::motion
