#pragma once
// Arm positioning (§4.5): a two-link inverse kinematics from the shoulder to the wrist with
// a natural elbow swivel (the elbow hangs down and a little out and back), kept within the
// shoulder's and elbow's ranges of motion; and wrist control independent of the arm (the
// hand's orientation is held whatever the arm does), within the wrist's range of motion.
#include "motion/gesture_space.h"
#include "motion/skeleton.h"

namespace animconv::motion {

struct ArmChain {
  Side side = Side::Right;
  int clavicle = -1, shoulder = -1, elbow = -1, wrist = -1;
  double upperLength = 0.3, foreLength = 0.27;
};

ArmChain armChain(const Skeleton& skeleton, Side side);

struct ArmSolution {
  Vec3 wristGoal{0};       // what was asked
  Vec3 wristReached{0};    // where the wrist is after limits
  double swivelDegrees = 0;
  bool withinReach = true; // the goal was inside the arm's reach
};

// Sets the shoulder and elbow of `pose` (the torso and clavicle are taken as they are)
// so that the wrist reaches `wristGoal` (figure frame).
ArmSolution solveArm(const Skeleton& skeleton, const ArmChain& arm, const Vec3& wristGoal, Pose& pose);

// Sets the radiocarpal (and the forearm's twist at the elbow) so that the hand has the
// world rotation `handRotation` (relative to rest, figure frame), within the joints' limits.
void solveWrist(const Skeleton& skeleton, const ArmChain& arm, const Quat& handRotation, Pose& pose);

// World rotation and position of the joint's parent for the current pose.
Mat4 parentWorld(const Skeleton& skeleton, const Pose& pose, int joint);

}  // namespace animconv::motion
