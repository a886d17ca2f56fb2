#pragma once
// Gesture phases as motion (§4.4, §4.5): for each hand, the preparation from wherever the
// hand is to the stroke's start, the stroke's trajectory, the hold, and the retraction to
// rest; co-articulated gestures go from one stroke straight into the next (no retraction),
// and beats are superimposed as a small down-and-up motion of the hand and wrist. Every
// channel (wrist position, hand direction, handshape) moves under its own speed limit, so
// a goal that cannot be reached in time is approached as far as possible.
#include <vector>

#include "behavior/score.h"
#include "motion/beat_pulse.h"
#include "motion/gesture_space.h"
#include "motion/handshapes.h"
#include "motion/motion_limits.h"
#include "motion/speed_limited_path.h"

namespace animconv::motion {

// Where the hand rests between gestures.
struct HandRest {
  Vec3 wrist{0};
  Quat orientation{1, 0, 0, 0};   // world delta from the rest pose
};

// The motion of one hand over the whole conversation.
class HandMotion {
 public:
  HandMotion(Side side, HandRest rest, const HandshapeLibrary& shapes, const MotionLimits& limits);

  // Plans every channel from the agent's gestures (aborted ones are skipped).
  void plan(const std::vector<behavior::Gesture>& gestures, const FigureGestureSpace& space);

  Vec3 wrist(double t) const;
  Quat orientation(double t) const;
  HandAngles shape(double t) const;
  double beat(double t) const;    // 0..1, the sum of the beats at t

  const SpeedLimitedPath<Vec3>& wristPath() const { return wrist_; }
  Side side() const { return side_; }

 private:
  Side side_;
  HandRest rest_;
  const HandshapeLibrary* shapes_;
  MotionLimits limits_;
  SpeedLimitedPath<Vec3> wrist_;
  SpeedLimitedPath<Quat> orientation_;
  SpeedLimitedPath<HandAngles> shape_;
  std::vector<BeatPulse> beats_;
};

}  // namespace animconv::motion
