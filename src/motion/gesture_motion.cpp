#include "motion/gesture_motion.h"

#include <algorithm>
#include <cmath>

#include "motion/gesture_hands.h"

namespace animconv::motion {

namespace {

using behavior::Gesture;
using behavior::HandPose;

double angleBetween(const Quat& a, const Quat& b) {
  double d = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return glm::degrees(2 * std::acos(std::min(1.0, d)));
}

// A gesture's phases as keys of the hand's path.
struct PhaseKey {
  double time;
  std::optional<HandPose> pose;  // nullopt: hold
  bool rest = false;
  bool heldStroke = false;       // the end of the post-stroke hold: the hold's relaxation
};

// What the goals of one hand are placed by.
struct HandFrame {
  Side side;
  const HandRest& rest;
  const HandshapeLibrary& shapes;
  const MotionLimits& limits;
  const FigureGestureSpace& space;
};

struct HandGoals {
  std::vector<Goal<Vec3>> wrist;
  std::vector<Goal<Quat>> orientation;
  std::vector<Goal<HandAngles>> shape;
};

// The stroke's poses placed in time (a standalone beat without a trajectory: the beat
// position); a key that leaves this hand out keeps its previous pose.
std::vector<std::pair<double, HandPose>> strokePoses(const Gesture& g, Side side) {
  const auto& ph = g.phases;
  std::vector<std::pair<double, HandPose>> stroke;
  std::optional<HandPose> last;
  for (const auto& k : g.trajectory) {
    auto p = handPoseAt(k, side);
    if (!p) p = last;
    if (!p) continue;
    stroke.emplace_back(ph.strokeStart + std::clamp(k.at, 0.0, 1.0) * (ph.strokeEnd - ph.strokeStart), *p);
    last = p;
  }
  if (stroke.empty()) stroke.emplace_back(ph.strokeStart, beatPose());
  return stroke;
}

// The phases of a gesture (§4.2, §4.5): preparation, stroke, post-stroke hold, retraction.
void appendPhaseKeys(std::vector<PhaseKey>& keys, const Gesture& g, const Gesture* next, Side side) {
  const auto& ph = g.phases;
  auto stroke = strokePoses(g, side);
  // Preparation: stay until the start, then move to the stroke's first pose by `ready`.
  keys.push_back({ph.start, std::nullopt});
  keys.push_back({std::max(ph.ready, ph.start), stroke.front().second});
  keys.push_back({ph.strokeStart, stroke.front().second});
  for (const auto& [t, p] : stroke) keys.push_back({t, p});
  // Hold after the stroke until relaxation.
  keys.push_back({std::max(ph.relax, ph.strokeEnd), stroke.back().second, false, true});
  // Retraction to rest, unless the next gesture takes the hand first (co-articulation).
  bool intoNext = g.coarticulated || (next && next->phases.start < ph.end);
  if (intoNext) return;
  keys.push_back({ph.end, std::nullopt, true});
  // A retraction muted by the speed limit goes on to rest before the next gesture or,
  // after the last one, within a second.
  keys.push_back({next ? std::min(next->phases.start, ph.end + 0.5) : ph.end + 0.5, std::nullopt, true});
}

// Relaxation drops the hands to rest (§4.4): quicker than a placed goal in every channel,
// and never stopped in mid-air; what the speed cannot fit finishes late.
void addRestGoal(HandGoals& goals, double time, const HandFrame& f) {
  const double quicker = f.limits.restSpeed / f.limits.handSpeed;
  goals.wrist.push_back({time, f.rest.wrist, false, true, f.limits.restSpeed});
  goals.orientation.push_back({time, f.rest.orientation, false, true, quicker * f.limits.wristAngularSpeed});
  goals.shape.push_back({time, f.shapes.neutral(), false, true, quicker * f.limits.handshapeAngularSpeed});
}

// A pose of the gesture in the figure's gesture space (§4.5), its handshape relaxed toward
// neutral by the phase's degree: the hold eases the shape.
void addPoseGoal(HandGoals& goals, const PhaseKey& k, const HandFrame& f) {
  const HandPose& p = *k.pose;
  goals.wrist.push_back({k.time, wristGoal(f.space, p, f.side)});
  goals.orientation.push_back(
      {k.time, handOrientation(directionVector(p.fingers, f.side), directionVector(p.palm, f.side), f.side)});
  const Relaxation& r = f.shapes.relaxation(p.handshape);
  goals.shape.push_back({k.time, f.shapes.relaxed(p.handshape, k.heldStroke ? r.hold : r.stroke)});
}

HandGoals handGoals(const std::vector<PhaseKey>& keys, const HandFrame& f) {
  HandGoals goals;
  double lastTime = -1e9;
  bool resting = true;
  for (const auto& k : keys) {
    if (k.time <= lastTime) continue;  // phases that take no time
    lastTime = k.time;
    if (!k.pose && !k.rest && resting) {  // waiting at rest: keep going there
      goals.wrist.push_back({k.time, f.rest.wrist});
      goals.orientation.push_back({k.time, f.rest.orientation});
      goals.shape.push_back({k.time, f.shapes.neutral()});
    } else if (!k.pose && !k.rest) {
      goals.wrist.push_back({k.time, {}, true});
      goals.orientation.push_back({k.time, {}, true});
      goals.shape.push_back({k.time, {}, true});
    } else if (k.rest) {
      addRestGoal(goals, k.time, f);
    } else {
      addPoseGoal(goals, k, f);
    }
    if (k.pose) resting = false;
    if (k.rest) resting = true;
  }
  return goals;
}

}  // namespace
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
  std::vector<const Gesture*> mine;
  beats_.clear();
  for (const auto& g : gestures) {
    if (g.aborted || !usesHand(g, side_)) continue;
    if (g.type == "beat") {
      beats_.push_back(beatPulse(g));
      if (g.superimposedOn) continue;  // over a running gesture: the pulse alone
    }
    mine.push_back(&g);
  }
  std::stable_sort(mine.begin(), mine.end(),
                   [](const Gesture* a, const Gesture* b) { return a->phases.start < b->phases.start; });

  std::vector<PhaseKey> keys;
  for (size_t i = 0; i < mine.size(); ++i)
    appendPhaseKeys(keys, *mine[i], i + 1 < mine.size() ? mine[i + 1] : nullptr, side_);
  HandGoals goals = handGoals(keys, {side_, rest_, *shapes_, limits_, space});
  double t0 = keys.empty() ? 0 : std::min(0.0, keys.front().time);
  wrist_.plan(goals.wrist, t0);
  orientation_.plan(goals.orientation, t0);
  shape_.plan(goals.shape, t0);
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
