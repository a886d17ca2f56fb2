#pragma once
// Speed limits of the human model (models/motion-limits.json, parsed once for behave and
// animate in scene/motion_limits.h): a goal out of reach in the time allowed is approached as
// far as possible (§4.5). animate uses the speeds and beatAmplitudeDegrees.
#include "scene/motion_limits.h"

namespace animconv::motion {

using scene::loadMotionLimits;
using scene::MotionLimits;

}  // namespace animconv::motion
