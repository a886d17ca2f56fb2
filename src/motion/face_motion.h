#pragma once
// The face as morph weights (§4.9, §4.10): facial actions (FACS action units) with their
// onset, apex and offset, blinks (AU45, also closing the eyelid joints), and lip shapes
// (the score's viseme weights on viseme_* targets; the jaw opens by the degrees the figure
// gives each target, else by each viseme's openness in models/visemes.json).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "behavior/score.h"
#include "motion/skeleton.h"

namespace animconv::motion {

using MorphWeights = std::map<std::string, double>;  // target name -> 0..1

// Jaw opening in degrees per morph target ("viseme_D" -> 13) from each viseme's openness
// (0..1) in models/visemes.json, for figures that give none.
std::map<std::string, double> jawDegreesFromVisemes(const std::filesystem::path& path);

class FaceMotion {
 public:
  // `jawDegrees`: target name -> temporomandibular opening at full weight.
  FaceMotion(const behavior::AgentScore& score, std::map<std::string, double> jawDegrees);

  // Morph weights at time t: AU<n> and viseme_<name>.
  MorphWeights weights(double t) const;
  // Sets the jaw (temporomandibular) and eyelids for the weights.
  void applyJoints(const Skeleton& skeleton, const MorphWeights& w, Pose& pose) const;

 private:
  const behavior::AgentScore* score_;
  std::map<std::string, double> jawDegrees_;
};

// The envelope of a facial action: 0 before start, up to `amount` at attackPeak, held to
// relax, back to 0 at end (smooth in between).
double actionEnvelope(const behavior::FacialAction& a, double t);

}  // namespace animconv::motion
