#pragma once
// The rigid segments of the figure: for each joint the surfaces it moves, built in the
// rest-pose frame of the whole figure (the writer moves them into the joint's frame).
#include <string>
#include <vector>

#include "figure/anthropometry.h"
#include "figure/mesh.h"
#include "figure/skeleton.h"

namespace animconv::figure {

struct Segment {
  std::string joint;
  std::vector<MeshPart> parts;  // one per material
  bool morph = false;           // carries the face's morph targets
};

// Torso, limbs, hands and feet (the head is in head.h).
std::vector<Segment> buildBodySegments(const BodyLandmarks& body, const std::vector<JointSpec>& joints);

// Merges parts of one material so each segment has one primitive per material.
void addPart(Segment& segment, MeshPart part);

const JointSpec& jointNamed(const std::vector<JointSpec>& joints, const std::string& name);

}  // namespace animconv::figure
