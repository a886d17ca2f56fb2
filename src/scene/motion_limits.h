#pragma once
// The human model's physical limits as data (models/motion-limits.json), read once for both
// stages that need them: behave times gestures with them (§4.4: foreshortened or aborted
// "given the physical constraints of the human model") and animate drives the figure under
// them (§4.5: speed limits, muted motions). The symbolic gesture space and the rest pose in
// the same file are behave's (behavior/gesture_limits.h reads them from `root`).
#include <filesystem>

namespace animconv {
class JsonNode;
}

namespace animconv::scene {

struct MotionLimits {
  // Speeds (animate and behave).
  double handSpeed = 1.5;                // m/s, the wrist's peak speed toward a goal
  double restSpeed = 3.0;                // m/s, its peak when the hands drop to rest (relaxation)
  double wristAngularSpeed = 400;        // deg/s, the hand's change of direction
  double handshapeAngularSpeed = 600;    // deg/s, any finger joint (§4.5: hand shape co-articulation)
  double headAngularSpeed = 250;         // deg/s, gaze shifts of the head
  double eyeAngularSpeed = 600;          // deg/s
  double beatAmplitudeDegrees = 8;       // wrist flexion of a beat (forearm half of it)
  // Phase durations (behave's gesture timing), seconds.
  double preparation = 0.45;             // a full preparation
  double relaxation = 0.5;               // a full relaxation
  double minPreparation = 0.15;          // below these a phase cannot be performed at all
  double minStroke = 0.12;
  double minRelaxation = 0.15;
  double restDwell = 0.3;                // the least time at rest that reads as a rest
};

// Missing fields keep their defaults; unknown fields and values out of range are located
// errors.
MotionLimits parseMotionLimits(const JsonNode& root);
MotionLimits loadMotionLimits(const std::filesystem::path& path);

}  // namespace animconv::scene
