#pragma once
// Assembles a figure (joints, segments, materials) into a glTF 2.0 binary with tinygltf.
// The bytes depend only on the inputs: no time stamps, members in a fixed order.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "figure/anthropometry.h"
#include "figure/segments.h"
#include "figure/skeleton.h"

namespace animconv::figure {

struct FigureAsset {
  FigureParams params;
  BodyLandmarks body{};
  std::vector<JointSpec> joints;
  std::vector<Segment> segments;
  std::vector<std::string> targetNames;              // of every morph segment, in order
  std::map<std::string, nlohmann::json> jointExtras;  // more node extras by joint name
};

// The .glb bytes.
std::string writeFigureGlb(const FigureAsset& asset);

}  // namespace animconv::figure
