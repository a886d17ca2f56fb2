#pragma once
// The head: a shaped skull and face whose skin, lips and mouth carry the morph targets of
// the facial action units (FACS, Ekman & Friesen; paper §4.6) and of the visemes (one per name
// of behavior/face_vocabulary.h's faceTargetNames), eyeballs
// with iris and pupil that turn, eyelids that close, brows that move, and a jaw.
#include <string>
#include <vector>

#include "behavior/face_vocabulary.h"
#include "figure/anthropometry.h"
#include "figure/segments.h"
#include "figure/skeleton.h"

namespace animconv::figure {

using behavior::faceTargetNames;

// Jaw rotation (degrees about temporomandibular's x axis) that goes with each target at
// weight 1, so the lower teeth follow the lower lip; in the jaw's node extras.
std::vector<std::pair<std::string, float>> jawOpeningDegrees();

std::vector<Segment> buildHeadSegments(const BodyLandmarks& body, const std::vector<JointSpec>& joints);

}  // namespace animconv::figure
