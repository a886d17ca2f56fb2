#pragma once
// A dyad gaze table (§4.8, after Cappella [6]): while an agent of a role holds the floor, the
// weights of the 12 states the pair can be in (3 activities of the floor holder x 4 gaze
// states), its share of the floor and its back-channel nod as listener. One format, parsed
// here, for the roles of models/gaze-defaults.json and an agent's "gaze" in the scene, where
// any part may be left out and is then the role's (behavior/dyad.h merges the two).
#include <array>
#include <optional>
#include <string>

#include "core/json_document.h"

namespace animconv::scene {

// The activities (rows) and gaze states (columns), in the order of behavior's enums.
inline const std::array<std::string, 3> kGazeActivities = {"talking", "bothTalking", "pausing"};
inline const std::array<std::string, 4> kDyadGazes = {"mutual", "holderOnly", "otherOnly", "neither"};

struct GazeTable {
  std::optional<double> floorShare;      // 0..1
  std::optional<double> backChannelNod;  // 0..1
  // weights[activity][gaze], any scale; a row that is absent is the role's.
  std::array<std::optional<std::array<double, 4>>, 3> states;
  JsonPlace place;                       // the table, for errors about what it lacks
  bool complete() const { return states[0] && states[1] && states[2]; }
};

// Throws a located Error for an unknown member, a weight out of range or a row whose
// weights are all zero.
GazeTable parseGazeTable(const JsonNode& node);

}  // namespace animconv::scene
