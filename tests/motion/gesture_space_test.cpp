// behave and animate judge reach in one gesture space (behavior/gesture_space.h): the metres
// behave times a preparation by are the metres animate moves the wrist.
#include <catch2/catch.hpp>

#include "behavior/gesture_limits.h"
#include "motion/gesture_space.h"
#include "committed_models.h"

using namespace animconv;
using namespace animconv::motion;

TEST_CASE("a move is as long for behave's timing as animate makes it, on both figures", "[motion]") {
  const behavior::GestureLimits limits = behavior::loadGestureLimits("models/motion-limits.json");
  std::vector<behavior::HandPose> poses;
  for (const char* h : {"shoulder", "chest", "abdomen", "belt"})
    for (const char* d : {"close", "slightly-forward", "forward"})
      for (const char* l : {"left", "center", "right"}) {
        behavior::HandPose p;
        p.height = h, p.distance = d, p.lateral = l;
        poses.push_back(p);
      }
  for (const char* model : {"jack-tall", "jack-stout"})
    for (const double scale : {0.8, 1.0, 1.2}) {
      const FigureGestureSpace space = gestureSpaceFor(test::figureSkeleton(model), limits.space, scale);
      int compared = 0;
      for (const Side side : {Side::Left, Side::Right}) {
        const bool left = side == Side::Left;
        // Goals the arm reaches unbounded: there the two stages must agree to the micrometre.
        auto reachable = [&](const behavior::HandPose& p) {
          const Vec3 free = space.origin + limits.space.offset(p, left, scale);
          return glm::length(free - space.shoulder[left ? 0 : 1]) <= 0.95 * space.reach;
        };
        for (const auto& a : poses)
          for (const auto& b : poses) {
            if (!reachable(a) || !reachable(b)) continue;
            INFO(model << " scale " << scale << ": " << a.height << "/" << a.distance << "/" << a.lateral << " to "
                       << b.height << "/" << b.distance << "/" << b.lateral);
            CHECK(glm::length(wristGoal(space, b, side) - wristGoal(space, a, side)) ==
                  Approx(limits.space.travel(a, b, left, scale)).margin(1e-9));
            ++compared;
          }
      }
      // Of the 23 328 pairs of these poses, the hundreds within reach of both hands' arms.
      CHECK(compared > 500);
    }
}

TEST_CASE("the gesture space puts the words where their names say, on the figure", "[motion]") {
  const behavior::GestureSpace words = behavior::loadGestureSpace("models/motion-limits.json");
  for (const char* model : {"jack-tall", "jack-stout"}) {
    const Skeleton sk = test::figureSkeleton(model);
    const FigureGestureSpace space = gestureSpaceFor(sk, words, 1.0);
    auto goal = [&](const char* h, const char* d, const char* l) {
      behavior::HandPose p;
      p.height = h, p.distance = d, p.lateral = l;
      return wristGoal(space, p, Side::Right);
    };
    const Vec3 shoulder = sk.restWorldPosition()[static_cast<size_t>(sk.index("r_shoulder"))];
    const Vec3 hip = sk.restWorldPosition()[static_cast<size_t>(sk.index("r_hip"))];
    INFO(model);
    CHECK(std::abs(goal("shoulder", "close", "center").y - shoulder.y) < 0.03);
    CHECK(goal("chest", "close", "center").y < shoulder.y);
    CHECK(goal("lap", "close", "center").y < hip.y + 0.05);
    CHECK(goal("chest", "far", "center").z > goal("chest", "close", "center").z + 0.2);
    CHECK(goal("chest", "close", "far-right").x < shoulder.x);  // beyond the right shoulder (-x)
    CHECK(goal("chest", "close", "far-left").x > 0.3);
  }
}
