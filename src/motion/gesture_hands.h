#pragma once
// Which hands a gesture moves, and each hand's pose at a stroke key (§4.5): a two-handed
// gesture that gives one hand only moves the other mirrored across the midline.
#include <optional>

#include "behavior/score.h"
#include "motion/gesture_space.h"

namespace animconv::motion {

// Whether the gesture moves this hand.
bool usesHand(const behavior::Gesture& g, Side side);

// The hand's pose at a stroke key: the key's own, else (for two-handed gestures) the other
// hand's mirrored across the midline.
std::optional<behavior::HandPose> handPoseAt(const behavior::StrokeKey& key, Side side);
behavior::HandPose mirrored(const behavior::HandPose& p);

}  // namespace animconv::motion
