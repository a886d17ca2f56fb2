#pragma once
// The morph targets of the face as displacement fields: facial action units (FACS: AU1 inner
// brow raiser, AU2 outer brow raiser, AU4 brow lowerer, AU12 lip corner puller, AU15 lip
// corner depressor, AU25 lips part, AU26 jaw drop, AU45 blink; paper §4.6) and Preston
// Blair's mouth shapes as Rhubarb Lip Sync names them (viseme_A .. viseme_H, viseme_X).
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "figure/face_geometry.h"

namespace animconv::figure {

enum class FacePart { Skin, UpperLip, LowerLip, MouthInside, Static };

// How far each target moves the mouth (scaled millimetres) and the jaw (degrees).
struct MouthShape {
  float upperUp = 0, lowerDown = 0, spread = 0, cornerUp = 0, forward = 0, lowerBack = 0, jawDegrees = 0;
};
MouthShape mouthShapeOf(const std::string& target);

// Where a target at weight 1 moves a point of the given part (rest-pose figure frame).
glm::vec3 faceOffset(const FaceFrame& face, const std::string& target, FacePart part, const glm::vec3& p);

// Where a target moves the brow at s (0 inner .. 1 outer) on a side (+1 left, -1 right).
glm::vec3 browOffset(const FaceFrame& face, const std::string& target, int side, float s);

}  // namespace animconv::figure
