#pragma once
// The figure's physical limits as gesture timing needs them (§4.4: a gesture is foreshortened
// or aborted when too little time is left "given the physical constraints of the human
// model"), read from models/motion-limits.json, the file animate reads for the same figure.
#include <filesystem>
#include <map>
#include <string>

#include "behavior/score.h"

namespace animconv {
class JsonNode;
}

namespace animconv::behavior {

struct GestureLimits {
  double handSpeed = 1.5;                // m/s, the wrist's peak speed
  double preparation = 0.45;             // seconds of a full preparation
  double relaxation = 0.5;               // seconds of a full relaxation
  double minPreparation = 0.15;          // below these a phase cannot be performed at all
  double minStroke = 0.12;
  double minRelaxation = 0.15;
  double restDwell = 0.3;                // the least time at rest that reads as a rest
  std::map<std::string, double> heights, distances, laterals;  // metres, see the file
  HandPose restLeft, restRight;

  double seconds(double metres) const { return metres / handSpeed; }
};

GestureLimits loadGestureLimits(const std::filesystem::path& path);
GestureLimits parseGestureLimits(const JsonNode& root);

}  // namespace animconv::behavior
