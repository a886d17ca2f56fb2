#include "motion/gesture_motion.h"

#include <algorithm>
#include <cmath>

namespace animconv::motion {

namespace {

using behavior::Gesture;
using behavior::HandPose;

double angleBetween(const Quat& a, const Quat& b) {
  double d = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return glm::degrees(2 * std::acos(std::min(1.0, d)));
}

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

// A beat with no gesture under it raises the hand to a beat position first (§4.4: beats
// arise from the rhythm of speaking; the hand rises a little in front of the belly).
HandPose beatPose() {
  HandPose p;
  p.height = "abdomen";
  p.distance = "slightly-forward";
  p.lateral = "center";
  p.fingers = "forward";
  p.palm = "in-up";
  p.handshape = "relaxed";
  return p;
}

}  // namespace

double BeatPulse::value(double t) const {
  if (t <= start || t >= end) return 0;
  double u = t < stroke ? (t - start) / std::max(1e-6, stroke - start) : (end - t) / std::max(1e-6, end - stroke);
  return amplitude * minimumJerk(u);
}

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

HandMotion::HandMotion(Side side, HandRest rest, const HandshapeLibrary& shapes, const MotionLimits& limits)
    : side_(side),
      rest_(rest),
      shapes_(&shapes),
      limits_(limits),
      wrist_(rest.wrist, limits.handSpeed, [](const Vec3& a, const Vec3& b) { return glm::length(b - a); },
             [](const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }),
      orientation_(rest.orientation, limits.wristAngularSpeed, angleBetween,
                   [](const Quat& a, const Quat& b, double t) { return glm::slerp(a, b, t); }),
      shape_(shapes.neutral(), limits.handshapeAngularSpeed, largestDifference, blend) {}

void HandMotion::plan(const std::vector<Gesture>& gestures, const FigureGestureSpace& space) {
  struct Key {
    double time;
    std::optional<HandPose> pose;  // nullopt: hold
    bool rest = false;
    bool heldStroke = false;       // the end of the post-stroke hold: the hold's relaxation
  };
  std::vector<const Gesture*> mine;
  beats_.clear();
  for (const auto& g : gestures) {
    if (g.aborted || !usesHand(g, side_)) continue;
    if (g.type == "beat") {
      beats_.push_back({g.phases.strokeStart < g.phases.stroke ? g.phases.strokeStart : g.phases.stroke - 0.12,
                        g.phases.stroke,
                        g.phases.strokeEnd > g.phases.stroke ? g.phases.strokeEnd : g.phases.stroke + 0.12, 1.0});
      if (g.superimposedOn) continue;  // over a running gesture: the pulse alone
    }
    mine.push_back(&g);
  }
  std::stable_sort(mine.begin(), mine.end(),
                   [](const Gesture* a, const Gesture* b) { return a->phases.start < b->phases.start; });

  std::vector<Key> keys;
  for (size_t i = 0; i < mine.size(); ++i) {
    const Gesture& g = *mine[i];
    const auto& ph = g.phases;
    const Gesture* next = i + 1 < mine.size() ? mine[i + 1] : nullptr;
    // The stroke's poses (a standalone beat without a trajectory: the beat position).
    std::vector<std::pair<double, HandPose>> stroke;
    std::optional<HandPose> last;
    for (const auto& k : g.trajectory) {
      auto p = handPoseAt(k, side_);
      if (!p) p = last;
      if (!p) continue;
      stroke.emplace_back(ph.strokeStart + std::clamp(k.at, 0.0, 1.0) * (ph.strokeEnd - ph.strokeStart), *p);
      last = p;
    }
    if (stroke.empty()) stroke.emplace_back(ph.strokeStart, beatPose());
    // Preparation: stay until the start, then move to the stroke's first pose by `ready`.
    keys.push_back({ph.start, std::nullopt});
    keys.push_back({std::max(ph.ready, ph.start), stroke.front().second});
    keys.push_back({ph.strokeStart, stroke.front().second});
    for (const auto& [t, p] : stroke) keys.push_back({t, p});
    // Hold after the stroke until relaxation.
    keys.push_back({std::max(ph.relax, ph.strokeEnd), stroke.back().second, false, true});
    // Retraction to rest, unless the next gesture takes the hand first (co-articulation).
    bool intoNext = g.coarticulated || (next && next->phases.start < ph.end);
    if (!intoNext) keys.push_back({ph.end, std::nullopt, true});
    // A retraction muted by the speed limit goes on to rest before the next gesture or,
    // after the last one, within a second.
    if (!intoNext) keys.push_back({next ? std::min(next->phases.start, ph.end + 0.5) : ph.end + 0.5, std::nullopt, true});
  }

  std::vector<Goal<Vec3>> wristGoals;
  std::vector<Goal<Quat>> orientGoals;
  std::vector<Goal<HandAngles>> shapeGoals;
  double lastTime = -1e9;
  bool resting = true;
  for (const auto& k : keys) {
    if (k.time <= lastTime) continue;  // phases that take no time
    lastTime = k.time;
    if (!k.pose && !k.rest && resting) {  // waiting at rest: keep going there
      wristGoals.push_back({k.time, rest_.wrist});
      orientGoals.push_back({k.time, rest_.orientation});
      shapeGoals.push_back({k.time, shapes_->neutral()});
    } else if (!k.pose && !k.rest) {
      wristGoals.push_back({k.time, {}, true});
      orientGoals.push_back({k.time, {}, true});
      shapeGoals.push_back({k.time, {}, true});
    } else if (k.rest) {
      // Relaxation drops the hands to rest (§4.4): quicker than a placed goal in every
      // channel, and never stopped in mid-air; what the speed cannot fit finishes late.
      const double quicker = limits_.restSpeed / limits_.handSpeed;
      wristGoals.push_back({k.time, rest_.wrist, false, true, limits_.restSpeed});
      orientGoals.push_back({k.time, rest_.orientation, false, true, quicker * limits_.wristAngularSpeed});
      shapeGoals.push_back({k.time, shapes_->neutral(), false, true, quicker * limits_.handshapeAngularSpeed});
    } else {
      const HandPose& p = *k.pose;
      wristGoals.push_back({k.time, wristGoal(space, p, side_)});
      Quat o = handOrientation(directionVector(p.fingers, side_), directionVector(p.palm, side_), side_);
      orientGoals.push_back({k.time, o});
      // Relaxed toward neutral by the phase's degree (§4.5): the hold eases the shape.
      const Relaxation& r = shapes_->relaxation(p.handshape);
      shapeGoals.push_back({k.time, shapes_->relaxed(p.handshape, k.heldStroke ? r.hold : r.stroke)});
    }
    if (k.pose) resting = false;
    if (k.rest) resting = true;
  }
  double t0 = keys.empty() ? 0 : std::min(0.0, keys.front().time);
  wrist_.plan(wristGoals, t0);
  orientation_.plan(orientGoals, t0);
  shape_.plan(shapeGoals, t0);
}

Vec3 HandMotion::wrist(double t) const { return wrist_.at(t); }
Quat HandMotion::orientation(double t) const { return orientation_.at(t); }
HandAngles HandMotion::shape(double t) const { return shape_.at(t); }

double HandMotion::beat(double t) const {
  double b = 0;
  for (const auto& p : beats_) b += p.value(t);
  return std::min(b, 1.0);
}

}  // namespace animconv::motion
