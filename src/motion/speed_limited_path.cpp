#include "motion/speed_limited_path.h"

#include <algorithm>

namespace animconv::motion {

double minimumJerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 + u * (-15 + 6 * u));
}

double reachableFraction(double distance, double seconds, double maxSpeed) {
  if (distance <= 1e-12) return 1;
  if (seconds <= 0) return 0;
  return std::min(1.0, maxSpeed * seconds / (kMinimumJerkPeak * distance));
}

}  // namespace animconv::motion
