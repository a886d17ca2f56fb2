#pragma once
// The gesture space (§4.5: "chest-high, slightly forward, and to the far left"), defined once
// for behave and animate: where each word of a hand pose in score.json (score.h's kHeights,
// kDistances, kLaterals) puts the wrist, in metres from the space's origin for a gesture
// space of 1. The origin is on the figure's midline at its sternum, in the plane of its
// shoulders; x is the figure's left, y up, z forward (the figure's frame). The table is
// models/motion-limits.json's gestureSpace. behave measures a move in it (how long the
// preparation takes, so whether a gesture is foreshortened or aborted, §4.4); animate puts
// the wrist at the same point of the figure, bounded by the arm's reach (motion/gesture_space.h).
#include <filesystem>
#include <map>
#include <string>

#include <glm/vec3.hpp>

#include "behavior/score.h"

namespace animconv {
class JsonNode;
}

namespace animconv::behavior {

struct GestureSpace {
  std::map<std::string, double> heights;    // above the sternum
  std::map<std::string, double> distances;  // in front of the shoulders
  std::map<std::string, double> laterals;   // from the midline toward the gesturer's right
  // At the same lateral word each hand keeps to its own side of it by this much: two hands
  // at the centre are a hand's breadth apart.
  static constexpr double kHandOffset = 0.05;

  // The wrist's offset from the origin for a pose of the left or right hand, in a space scaled
  // by `scale` about its centre just in front of the chest ("touching" on the midline at
  // sternum height): "children's gestures are larger than adults'" (§4.5). An unknown word
  // is an Error naming it.
  glm::dvec3 offset(const HandPose& pose, bool leftHand, double scale) const;
  // How far the wrist of one hand moves from one pose to another.
  double travel(const HandPose& from, const HandPose& to, bool leftHand, double scale) const;
};

// The file's "gestureSpace" object: every word of each vocabulary, in metres.
GestureSpace parseGestureSpace(const JsonNode& node);
GestureSpace loadGestureSpace(const std::filesystem::path& motionLimitsFile);

}  // namespace animconv::behavior
