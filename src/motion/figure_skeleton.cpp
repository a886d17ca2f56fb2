#include "motion/figure_skeleton.h"

namespace animconv::motion {

Skeleton skeletonFromFigure(const figure::FigureModel& fig) {
  std::vector<Joint> joints;
  joints.reserve(fig.joints.size());
  for (const auto& fj : fig.joints) {
    Joint j;
    j.name = fj.name;
    j.parent = fj.parent;
    j.restTranslation = fj.restTranslation;
    j.restRotation = fj.restRotation;
    j.limits = JointLimits{Vec3(fj.limits.x[0], fj.limits.y[0], fj.limits.z[0]),
                           Vec3(fj.limits.x[1], fj.limits.y[1], fj.limits.z[1])};
    joints.push_back(j);
  }
  Measures m;
  m.height = fig.height;
  m.armLength = fig.armLength;
  m.shoulderWidth = fig.shoulderWidth;
  m.eyeHeight = fig.eyeHeight;
  return Skeleton(std::move(joints), m);
}

}  // namespace animconv::motion
