#pragma once
// The agent's gesture space (§4.5): symbolic goals such as "chest-high, slightly forward,
// far left" and wrist directions such as "fingers forward and up, palm right", all from the
// gesturer's point of view, turned into metres and unit vectors in the figure's frame
// (facing +Z, y up, the figure's left is +X). The space is scaled by the agent's
// gesture-space size and by the figure's proportions.
#include <string>

#include "behavior/score.h"
#include "motion/skeleton.h"

namespace animconv::motion {

enum class Side { Left, Right };
const char* sideName(Side s);              // "l", "r": the H-Anim joint prefix
inline double sideSign(Side s) { return s == Side::Left ? 1.0 : -1.0; }  // +X is the left

struct GestureSpace {
  double chestY = 1.3;                     // centre of the space
  std::array<double, 6> heightY{};         // kHeights in order, metres above the floor
  std::array<double, 5> forwardZ{};        // kDistances, metres in front of the shoulders
  std::array<double, 5> lateralX{};        // kLaterals, metres from the midline (+X = left)
  double scale = 1.0;                      // the agent's gestureSpace
  std::array<Vec3, 2> shoulder{};          // left, right shoulder joints at rest
  double reach = 0.6;                      // shoulder to wrist, arm straight
};

// Landmarks from the figure's rest pose: shoulder, hip and eye heights, arm length.
GestureSpace gestureSpaceFor(const Skeleton& skeleton, double gestureSpaceScale);

// The wrist position (figure frame) a hand pose asks for.
Vec3 wristGoal(const GestureSpace& space, const behavior::HandPose& pose, Side side);

// "forward-up" -> a unit vector in the figure's frame; "in" is toward the midline.
Vec3 directionVector(const std::string& words, Side side);

// The hand's world (figure-frame) rotation, relative to rest, that points the fingers along
// `fingers` and turns the palm toward `palm` (made perpendicular to the fingers).
Quat handOrientation(const Vec3& fingers, const Vec3& palm, Side side);

// Rest directions of the hand (arm hanging, fingers down, palm toward the thigh).
inline Vec3 restFingerDirection() { return Vec3(0, -1, 0); }
inline Vec3 restPalmDirection(Side s) { return Vec3(-sideSign(s), 0, 0); }

}  // namespace animconv::motion
