#pragma once
// The agent's gesture space on its figure (§4.5): symbolic goals such as "chest-high,
// slightly forward, far left" put the wrist where behave's gesture space (behavior/
// gesture_space.h, the one definition both stages use) says, from the figure's sternum and
// shoulders, scaled by the agent's gesture-space size and bounded by the arm's reach; wrist
// directions such as "fingers forward and up, palm right" become unit vectors. All from the
// gesturer's point of view, in the figure's frame (facing +Z, y up, the figure's left is +X).
#include <array>
#include <string>

#include "behavior/gesture_space.h"
#include "behavior/score.h"
#include "motion/skeleton.h"

namespace animconv::motion {

enum class Side { Left, Right };
const char* sideName(Side s);              // "l", "r": the H-Anim joint prefix
inline double sideSign(Side s) { return s == Side::Left ? 1.0 : -1.0; }  // +X is the left

struct FigureGestureSpace {
  behavior::GestureSpace space;
  double scale = 1.0;                      // the agent's gestureSpace
  Vec3 origin{0, 1.3, 0};                  // the sternum on the midline, in the shoulders' plane
  std::array<Vec3, 2> shoulder{};          // left, right shoulder joints at rest
  double reach = 0.6;                      // shoulder to wrist, arm straight
};

// The space on a figure at rest: its sternum 30 % of the way from the shoulders down to the
// hips, its shoulders, its arm's reach.
FigureGestureSpace gestureSpaceFor(const Skeleton& skeleton, const behavior::GestureSpace& space,
                                   double gestureSpaceScale);

// The wrist position (figure frame) a hand pose asks for.
Vec3 wristGoal(const FigureGestureSpace& space, const behavior::HandPose& pose, Side side);

// "forward-up" -> a unit vector in the figure's frame; "in" is toward the midline.
Vec3 directionVector(const std::string& words, Side side);

// The hand's world (figure-frame) rotation, relative to rest, that points the fingers along
// `fingers` and turns the palm toward `palm` (made perpendicular to the fingers).
Quat handOrientation(const Vec3& fingers, const Vec3& palm, Side side);

// Rest directions of the hand (arm hanging, fingers down, palm toward the thigh).
inline Vec3 restFingerDirection() { return Vec3(0, -1, 0); }
inline Vec3 restPalmDirection(Side s) { return Vec3(-sideSign(s), 0, 0); }

}  // namespace animconv::motion
