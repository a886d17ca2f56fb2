#include "behavior/gesture_hands.h"

#include <algorithm>
#include <cmath>

namespace animconv::behavior {

bool usesLeft(const std::string& hands) { return hands != "right"; }
bool usesRight(const std::string& hands) { return hands != "left"; }

HandState restHands(const GestureLimits& limits) { return HandState{limits.restLeft, limits.restRight}; }

double travelTo(const HandState& from, const StrokeKey& key, const std::string& hands, const GestureLimits& limits,
                double scale) {
  double d = 0;
  if (usesLeft(hands) && key.left) d = std::max(d, limits.space.travel(from.left, *key.left, true, scale));
  if (usesRight(hands) && key.right) d = std::max(d, limits.space.travel(from.right, *key.right, false, scale));
  return d;
}

double strokePathMetres(const std::vector<StrokeKey>& keys, const std::string& hands, const GestureLimits& limits,
                        double scale) {
  if (keys.empty()) return 0;
  HandState at{keys.front().left.value_or(HandPose{}), keys.front().right.value_or(HandPose{})};
  double longest = 0;
  for (size_t i = 1; i < keys.size(); ++i) {
    longest = std::max(longest, travelTo(at, keys[i], hands, limits, scale));
    at = handsAfter(at, keys[i]);
  }
  return longest;
}

static std::string stepWord(const std::vector<std::string>& scale, const std::string& from, const std::string& to) {
  auto a = std::find(scale.begin(), scale.end(), from), b = std::find(scale.begin(), scale.end(), to);
  if (a == scale.end() || b == scale.end() || a == b) return from;
  return a < b ? *(a + 1) : *(a - 1);
}

HandPose stepToward(const HandPose& pose, const HandPose& toward) {
  HandPose p = pose;
  p.height = stepWord(kHeights, pose.height, toward.height);
  p.distance = stepWord(kDistances, pose.distance, toward.distance);
  p.lateral = stepWord(kLaterals, pose.lateral, toward.lateral);
  return p;
}

HandState handsAfter(const HandState& before, const StrokeKey& key) {
  HandState s = before;
  if (key.left) s.left = *key.left;
  if (key.right) s.right = *key.right;
  return s;
}

}  // namespace animconv::behavior
