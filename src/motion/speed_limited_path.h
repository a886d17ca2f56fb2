#pragma once
// A channel of motion toward a sequence of timed goals under a maximum speed (§4.5): each
// segment moves from where the previous one actually ended with a minimum-jerk profile;
// when its goal is too far for the time allowed at the channel's peak speed, the motion is
// muted: it goes as far toward the goal as the speed allows and the next segment starts
// from there.
#include <functional>
#include <vector>

namespace animconv::motion {

// The minimum-jerk position profile on [0, 1]: 10u^3 - 15u^4 + 6u^5.
double minimumJerk(double u);
// Peak speed of a minimum-jerk move of length d in time T is kMinimumJerkPeak * d / T.
inline constexpr double kMinimumJerkPeak = 1.875;

// The fraction of a move of size `distance` that a peak speed allows in `seconds`.
double reachableFraction(double distance, double seconds, double maxSpeed);

template <typename V>
struct Goal {
  double time = 0;
  V value{};
  bool hold = false;  // stay where the motion is until `time` (value unused)
  // A goal that must be reached (the hands dropping to rest): when the speed does not allow
  // it by `time`, the move takes the time it needs and ends late instead of stopping short.
  bool late = false;
  double maxSpeed = 0;  // this move's peak speed; 0: the channel's
};

// One planned segment: from `from` at t0 to `to` (muted when `fraction` < 1) at t1.
template <typename V>
struct Segment {
  double t0 = 0, t1 = 0;
  V from{}, to{};
  double fraction = 1;
};

// Traits for a value type: distance(a, b) and mix(a, b, t).
template <typename V>
class SpeedLimitedPath {
 public:
  using Distance = std::function<double(const V&, const V&)>;
  using Mix = std::function<V(const V&, const V&, double)>;

  SpeedLimitedPath(V start, double maxSpeed, Distance distance, Mix mix)
      : start_(start), maxSpeed_(maxSpeed), distance_(std::move(distance)), mix_(std::move(mix)) {}

  // Goals in time order from time `t0`; a goal no later than the one before it (or than a
  // late move's end) has no time to move and is skipped (motion never jumps).
  void plan(const std::vector<Goal<V>>& goals, double t0 = 0) {
    segments_.clear();
    V at = start_;
    double t = t0;
    for (const auto& g : goals) {
      if (g.time <= t) continue;
      Segment<V> s;
      s.t0 = t, s.t1 = g.time, s.from = at;
      V goal = g.hold ? at : g.value;
      double d = distance_(at, goal);
      const double speed = g.maxSpeed > 0 ? g.maxSpeed : maxSpeed_;
      s.fraction = reachableFraction(d, s.t1 - s.t0, speed);
      if (g.late && s.fraction < 1) {
        s.t1 = s.t0 + kMinimumJerkPeak * d / speed;
        s.fraction = 1;
      }
      s.to = s.fraction >= 1 ? goal : mix_(at, goal, s.fraction);
      segments_.push_back(s);
      at = s.to;
      t = s.t1;
    }
    end_ = at;
  }

  V at(double time) const {
    if (segments_.empty()) return start_;
    if (time <= segments_.front().t0) return segments_.front().from;
    for (const auto& s : segments_)
      if (time < s.t1) {
        if (time < s.t0) return s.from;
        return mix_(s.from, s.to, minimumJerk((time - s.t0) / (s.t1 - s.t0)));
      }
    return end_;
  }

  const std::vector<Segment<V>>& segments() const { return segments_; }

 private:
  V start_;
  double maxSpeed_;
  Distance distance_;
  Mix mix_;
  std::vector<Segment<V>> segments_;
  V end_{};
};

}  // namespace animconv::motion
