#pragma once
// Gaze and head motion (§4.8, §4.10): a change of gaze supplies a 3D point to look at and
// a time in which to move; the head turns toward it and the eyes follow the head onto the
// point, and the gaze is sustained until another shift. A head nod is a sequence of neck
// rotations (vc4, skullbase) with an angle and an angular velocity for each cycle.
#include <vector>

#include "behavior/score.h"
#include "motion/motion_limits.h"
#include "motion/skeleton.h"
#include "motion/speed_limited_path.h"

namespace animconv::motion {

class GazeMotion {
 public:
  // `eyeCentre` in the figure frame; `initial` is where the agent looks at the start.
  GazeMotion(Vec3 eyeCentre, Vec3 initial, const MotionLimits& limits);

  // Gaze points of the shifts must already be in the figure frame.
  void plan(const std::vector<behavior::GazeShift>& shifts, const std::vector<Vec3>& pointsInFigure);

  Vec3 point(double t) const { return path_.at(t); }
  // Yaw (about +y, toward +x) and pitch (positive: down) of the head toward the point.
  glm::dvec2 headAngles(double t) const;

 private:
  Vec3 eye_;
  SpeedLimitedPath<Vec3> path_;
};

// The head's extra pitch (nod, positive down), yaw (shake) and roll (tilt), degrees, at t.
glm::dvec3 headMoveAngles(const std::vector<behavior::HeadMove>& moves, double t);

// Sets vc4 and skullbase for head angles (degrees: yaw, pitch, roll) and aims both
// eyeballs at `point` (figure frame).
void applyGaze(const Skeleton& skeleton, const glm::dvec3& headDegrees, const Vec3& point, Pose& pose);

// A rotation given about the figure's rest axes, as a joint's local rotation.
Quat restAxesRotation(const Skeleton& skeleton, int joint, const Quat& worldDelta);

}  // namespace animconv::motion
