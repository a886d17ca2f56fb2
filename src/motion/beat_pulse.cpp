#include "motion/beat_pulse.h"

#include <algorithm>

#include "motion/speed_limited_path.h"

namespace animconv::motion {

using behavior::Gesture;
using behavior::HandPose;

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

BeatPulse beatPulse(const Gesture& g) {
  const auto& ph = g.phases;
  return {ph.strokeStart < ph.stroke ? ph.strokeStart : ph.stroke - 0.12, ph.stroke,
          ph.strokeEnd > ph.stroke ? ph.strokeEnd : ph.stroke + 0.12, 1.0};
}

double BeatPulse::value(double t) const {
  if (t <= start || t >= end) return 0;
  double u = t < stroke ? (t - start) / std::max(1e-6, stroke - start) : (end - t) / std::max(1e-6, end - stroke);
  return amplitude * minimumJerk(u);
}

}  // namespace animconv::motion
