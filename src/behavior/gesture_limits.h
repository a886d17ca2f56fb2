#pragma once
// The figure's physical limits as gesture timing needs them (§4.4: a gesture is foreshortened
// or aborted when too little time is left "given the physical constraints of the human
// model"), read from models/motion-limits.json, the file animate reads for the same figure.
#include <filesystem>
#include <map>
#include <string>

#include "behavior/gesture_space.h"
#include "behavior/score.h"
#include "scene/motion_limits.h"

namespace animconv {
class JsonNode;
}

namespace animconv::behavior {

// The speeds and phase durations (scene::MotionLimits: handSpeed, preparation, relaxation,
// minPreparation, minStroke, minRelaxation, restDwell, ...), the gesture space (shared with
// animate) and, behave's own, the hands' rest pose in it.
struct GestureLimits : scene::MotionLimits {
  GestureSpace space;
  HandPose restLeft, restRight;

  double seconds(double metres) const { return metres / handSpeed; }
};

// `handshapes`: the names the rest poses' handshapes may take (gesture_dictionary.h).
GestureLimits loadGestureLimits(const std::filesystem::path& path, const HandshapeNames& handshapes = {});
GestureLimits parseGestureLimits(const JsonNode& root, const HandshapeNames& handshapes = {});

}  // namespace animconv::behavior
