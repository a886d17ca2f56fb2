#pragma once
// Speed limits of the human model as data (models/motion-limits.json), shared with the
// gesture timing in behave: a goal out of reach in the time allowed is approached as far as
// possible (§4.5, §4.4 "the physical constraints of the human model").
#include <filesystem>

namespace animconv::motion {

struct MotionLimits {
  double handSpeed = 1.5;                // m/s, the wrist's peak speed
  double restSpeed = 3.0;                // m/s, its peak when the hands drop to rest (relaxation)
  double wristAngularSpeed = 400;        // deg/s, the hand's change of direction
  double handshapeAngularSpeed = 600;    // deg/s, any finger joint (§4.5: hand shape co-articulation)
  double headAngularSpeed = 250;         // deg/s, gaze shifts of the head
  double eyeAngularSpeed = 600;          // deg/s
  double beatAmplitudeDegrees = 8;       // wrist flexion of a beat (forearm half of it)
};

// Missing fields keep their defaults; other stages' fields are ignored.
MotionLimits loadMotionLimits(const std::filesystem::path& path);

}  // namespace animconv::motion
