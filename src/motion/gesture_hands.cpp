#include "motion/gesture_hands.h"

#include <string>

namespace animconv::motion {

namespace {

using behavior::Gesture;
using behavior::HandPose;

std::string mirrorWord(const std::string& w) {
  if (w == "left") return "right";
  if (w == "right") return "left";
  if (w == "far-left") return "far-right";
  if (w == "far-right") return "far-left";
  return w;
}

std::string mirrorDirection(const std::string& words) {
  std::string out;
  size_t start = 0;
  while (true) {
    size_t dash = words.find('-', start);
    std::string w = words.substr(start, dash == std::string::npos ? std::string::npos : dash - start);
    out += (out.empty() ? "" : "-") + mirrorWord(w);
    if (dash == std::string::npos) break;
    start = dash + 1;
  }
  return out;
}

}  // namespace

bool usesHand(const Gesture& g, Side side) {
  if (g.hands == "both") return true;
  return g.hands == (side == Side::Left ? "left" : "right");
}

HandPose mirrored(const HandPose& p) {
  HandPose m = p;
  m.lateral = mirrorWord(p.lateral);
  m.fingers = mirrorDirection(p.fingers);
  m.palm = mirrorDirection(p.palm);
  return m;
}

std::optional<HandPose> handPoseAt(const behavior::StrokeKey& key, Side side) {
  const auto& own = side == Side::Left ? key.left : key.right;
  const auto& other = side == Side::Left ? key.right : key.left;
  if (own) return own;
  if (other) return mirrored(*other);
  return std::nullopt;
}

}  // namespace animconv::motion
