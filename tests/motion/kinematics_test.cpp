// Forward and inverse kinematics round trips, Euler limits, and wrist control (§4.5).
#include <catch2/catch.hpp>

#include "core/rng.h"
#include "motion/arm_ik.h"
#include "motion/gesture_space.h"
#include "motion/skeleton.h"
#include "committed_models.h"

using namespace animconv;
using namespace animconv::motion;

namespace {

Vec3 wristOf(const Skeleton& sk, const Pose& p, Side side) {
  return positionOf(sk.forward(p)[static_cast<size_t>(sk.index(std::string(sideName(side)) + "_radiocarpal"))]);
}

bool poseWithinLimits(const Skeleton& sk, const Pose& p, std::string* which = nullptr) {
  for (int j = 0; j < sk.size(); ++j)
    if (sk.joint(j).limits && !withinRange(*sk.joint(j).limits, p.rotations[static_cast<size_t>(j)], 0.05)) {
      if (which) *which = sk.joint(j).name;
      return false;
    }
  return true;
}

}  // namespace

TEST_CASE("forward kinematics of the rest pose gives the rest positions") {
  Skeleton sk = test::figureSkeleton("jack-tall");
  auto world = sk.forward(sk.restPose());
  for (int j = 0; j < sk.size(); ++j)
    CHECK(glm::length(positionOf(world[static_cast<size_t>(j)]) - sk.restWorldPosition()[static_cast<size_t>(j)]) < 1e-9);
}

TEST_CASE("Euler XYZ angles round trip and clamp to the range of motion") {
  Rng rng(7, "test/euler");
  for (int i = 0; i < 200; ++i) {
    Vec3 e(rng.uniform(-170, 170), rng.uniform(-85, 85), rng.uniform(-170, 170));
    Vec3 back = eulerXYZFromRotation(rotationFromEulerXYZ(e));
    CHECK(glm::length(back - e) < 1e-6);
  }
  RangeOfMotion elbow{{-150, 0}, {-90, 90}, {0, 0}};
  Quat over = rotationFromEulerXYZ(Vec3(-170, 20, 15));
  Quat clamped = clampToRange(elbow, over);
  CHECK(withinRange(elbow, clamped));
  CHECK(glm::length(eulerXYZFromRotation(clamped) - Vec3(-150, 20, 0)) < 1e-6);
}

TEST_CASE("inverse kinematics finds the wrist that forward kinematics placed") {
  Skeleton sk = test::figureSkeleton("jack-tall");
  Rng rng(11, "test/ik");
  for (Side side : {Side::Left, Side::Right}) {
    ArmChain arm = armChain(sk, side);
    int done = 0;
    for (int i = 0; i < 400 && done < 60; ++i) {
      // A random arm configuration inside the range of motion, in front of the body.
      Pose p = sk.restPose();
      double s = sideSign(side);
      p.rotations[static_cast<size_t>(arm.shoulder)] =
          rotationFromEulerXYZ(Vec3(rng.uniform(-110, 0), s * rng.uniform(-30, 30), s * rng.uniform(-10, 60)));
      p.rotations[static_cast<size_t>(arm.elbow)] = rotationFromEulerXYZ(Vec3(rng.uniform(-120, -15), 0, 0));
      Vec3 target = wristOf(sk, p, side);
      if (target.z < 0.1) continue;  // behind the frontal plane: not gesture space
      ++done;
      Pose q = sk.restPose();
      ArmSolution sol = solveArm(sk, arm, target, q);
      INFO("side " << sideName(side) << " target " << target.x << " " << target.y << " " << target.z);
      CHECK(glm::length(wristOf(sk, q, side) - target) < 0.001);
      CHECK(glm::length(sol.wristReached - target) < 0.001);
      std::string which;
      CHECK(poseWithinLimits(sk, q, &which));
    }
    CHECK(done >= 30);
  }
}

TEST_CASE("every symbolic goal of the gesture space is reached within the arm's limits") {
  Skeleton sk = test::figureSkeleton("jack-tall");
  const FigureGestureSpace space = test::figureSpace(sk);
  int reached = 0, total = 0;
  for (Side side : {Side::Left, Side::Right}) {
    ArmChain arm = armChain(sk, side);
    for (const auto& h : behavior::kHeights)
      for (const auto& d : behavior::kDistances)
        for (const auto& l : behavior::kLaterals) {
          behavior::HandPose hp;
          hp.height = h, hp.distance = d, hp.lateral = l;
          Vec3 goal = wristGoal(space, hp, side);
          Pose p = sk.restPose();
          ArmSolution sol = solveArm(sk, arm, goal, p);
          std::string which;
          INFO(h << " " << d << " " << l << " " << sideName(side) << ": " << which);
          CHECK(poseWithinLimits(sk, p, &which));
          ++total;
          if (glm::length(sol.wristReached - goal) < 0.02) ++reached;
        }
  }
  // Goals across the body and at the lap are partly beyond the arm's range of motion and are
  // only approached (§4.5); the rest are reached.
  CHECK(reached >= total * 6 / 10);
}

TEST_CASE("the wrist holds its direction independently of the arm") {
  Skeleton sk = test::figureSkeleton("jack-tall");
  const FigureGestureSpace space = test::figureSpace(sk);
  ArmChain arm = armChain(sk, Side::Right);
  // "point the fingers forward and up, and the palm left" (§4.5), at two arm positions.
  Quat goal = handOrientation(directionVector("forward-up", Side::Right), directionVector("left", Side::Right), Side::Right);
  for (const char* lateral : {"center", "right"}) {
    behavior::HandPose hp;
    hp.height = "chest", hp.distance = "forward", hp.lateral = lateral;
    Pose p = sk.restPose();
    solveArm(sk, arm, wristGoal(space, hp, Side::Right), p);
    solveWrist(sk, arm, goal, p);
    Quat hand = rotationOf(sk.forward(p)[static_cast<size_t>(arm.wrist)]);
    Vec3 fingers = hand * restFingerDirection();
    Vec3 wanted = glm::normalize(Vec3(0, 1, 1));
    INFO(lateral << ": fingers " << fingers.x << " " << fingers.y << " " << fingers.z);
    CHECK(glm::dot(fingers, wanted) > std::cos(glm::radians(25.0)));
    CHECK(poseWithinLimits(sk, p));
  }
}

TEST_CASE("symbolic directions follow the gesturer's point of view") {
  CHECK(glm::length(directionVector("forward-up", Side::Left) - glm::normalize(Vec3(0, 1, 1))) < 1e-9);
  CHECK(directionVector("left", Side::Right).x == Approx(1));   // the figure's left is +x
  CHECK(directionVector("in", Side::Right).x == Approx(1));     // the right hand's midline side
  CHECK(directionVector("in", Side::Left).x == Approx(-1));
  CHECK_THROWS(directionVector("sideways", Side::Left));
}
