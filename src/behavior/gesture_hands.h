#pragma once
// Where the hands are in the symbolic gesture space, and how far (in metres, in the gesture
// space animate moves them in, gesture_space.h) a move between two poses goes: what the speed
// limits of §4.4 are checked against.
#include <optional>
#include <string>
#include <vector>

#include "behavior/gesture_limits.h"
#include "behavior/score.h"

namespace animconv::behavior {

struct HandState {
  HandPose left, right;
};

HandState restHands(const GestureLimits& limits);

// The longest move either hand the gesture uses makes from `from` to the key's poses.
double travelTo(const HandState& from, const StrokeKey& key, const std::string& hands, const GestureLimits& limits,
                double scale);

// The longest move between successive keys of a stroke (the stroke's own path).
double strokePathMetres(const std::vector<StrokeKey>& keys, const std::string& hands, const GestureLimits& limits,
                        double scale);

// One step of each symbolic coordinate toward `toward`: a gesture made smaller (foreshortened).
HandPose stepToward(const HandPose& pose, const HandPose& toward);

// The hands after a stroke: each hand the key places there, the others where they were.
HandState handsAfter(const HandState& before, const StrokeKey& key);

bool usesLeft(const std::string& hands);
bool usesRight(const std::string& hands);

}  // namespace animconv::behavior
