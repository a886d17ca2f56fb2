#pragma once
// The handshape library (§4.5): primitives of hand gesture as data (models/handshapes.json),
// each a set of finger-joint angles, with relaxation toward the neutral hand by degrees.
// Angles are anatomical: flexion curls a finger toward the palm, spread turns it toward the
// thumb side (negative: toward the little finger), the thumb's abduction lifts it away from
// the palm.
#include "core/json_document.h"
#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "motion/gesture_space.h"
#include "motion/skeleton.h"

namespace animconv::motion {

// Degrees. Fingers 0 = thumb .. 4 = little finger (H-Anim 1..5); per finger:
// thumb: carpometacarpal flexion, carpometacarpal abduction, metacarpophalangeal, interphalangeal;
// others: metacarpophalangeal flexion, spread, proximal and distal interphalangeal flexion.
using HandAngles = std::array<std::array<double, 4>, 5>;

HandAngles blend(const HandAngles& a, const HandAngles& b, double t);  // a + t (b - a)
double largestDifference(const HandAngles& a, const HandAngles& b);   // degrees

// How far each gesture phase relaxes a handshape toward the neutral hand (§4.5 "varying
// degrees of relaxation towards a neutral hand position"): 0 = the shape itself, 1 = neutral.
// `stroke`: the shape at the stroke's keys (and the ready pose before it); `hold`: the shape
// the hand has relaxed to by the end of the post-stroke hold. Retraction always ends neutral.
struct Relaxation {
  double stroke = 0;
  double hold = 0;
};

class HandshapeLibrary {
 public:
  static HandshapeLibrary load(const std::filesystem::path& path);  // located errors
  static HandshapeLibrary parse(const JsonNode& root);

  const HandAngles& shape(const std::string& name) const;  // throws Error when unknown
  bool has(const std::string& name) const { return shapes_.count(name) > 0; }
  const std::string& neutralName() const { return neutral_; }
  const HandAngles& neutral() const { return shape(neutral_); }
  // The shape relaxed toward neutral: 0 = the shape itself, 1 = the neutral hand.
  HandAngles relaxed(const std::string& name, double relaxation) const;
  // The degrees of relaxation for a shape: its own "relaxation" entry, else the library's.
  const Relaxation& relaxation(const std::string& name) const;
  const std::map<std::string, HandAngles>& shapes() const { return shapes_; }
  std::vector<std::string> names() const;

 private:
  std::map<std::string, HandAngles> shapes_;
  Relaxation relaxation_;                          // the library's default per phase
  std::map<std::string, Relaxation> ownRelaxation_;  // shapes that override it
  std::string neutral_ = "relaxed";
};

// Sets the finger joints of one hand in `pose` (limits are applied by the caller).
void applyHandshape(const Skeleton& skeleton, Side side, const HandAngles& angles, Pose& pose);

}  // namespace animconv::motion
