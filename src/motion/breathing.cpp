#include "motion/breathing.h"

#include <cmath>

#include "motion/gaze_motion.h"

namespace animconv::motion {

double Breathing::inhalation(double t) const { return 0.5 - 0.5 * std::cos(2 * M_PI * (t / period + phase)); }

void Breathing::apply(const Skeleton& sk, double t, Pose& pose) const {
  double b = inhalation(t);
  // Extension of the thoracic spine tilts the chest up and back: -x at rest.
  for (const char* name : {"vt10", "vt1"}) {
    int j = sk.find(name);
    if (j >= 0)
      pose.rotations[static_cast<size_t>(j)] =
          restAxesRotation(sk, j, glm::angleAxis(glm::radians(-0.5 * chestDegrees * b), Vec3(1, 0, 0)));
  }
  // The clavicles rise: each shoulder girdle turns up about the forward axis.
  for (int s = 0; s < 2; ++s) {
    int j = sk.find(s == 0 ? "l_sternoclavicular" : "r_sternoclavicular");
    double sign = s == 0 ? 1 : -1;  // the left is +x: lifting it turns about +z
    if (j >= 0)
      pose.rotations[static_cast<size_t>(j)] =
          restAxesRotation(sk, j, glm::angleAxis(glm::radians(sign * shoulderDegrees * b), Vec3(0, 0, 1)));
  }
}

}  // namespace animconv::motion
