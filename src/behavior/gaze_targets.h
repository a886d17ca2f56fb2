#pragma once
// Gaze targets as 3D points (§4.10: "supplying the human model with a 3D coordinate at which
// to look and a time in which to move"). Points come from the agents' positions in the scene
// and a nominal eye height; "left" and "right" are the looker's own.
#include <array>
#include <string>

#include "scene/scene.h"

namespace animconv::behavior {

inline constexpr double kEyeHeight = 1.6;         // metres above the floor
inline const std::vector<std::string> kGazeTargets = {"other", "up", "away-left", "away-right", "down"};

// The point `agent` looks at for a symbolic target: "other" (the eyes of the agent `at`; with
// two agents `at` may be empty: the other one), "up" (slightly above them), "away-left",
// "away-right" (40 degrees aside, 2 m off), "down".
std::array<double, 3> gazePoint(const scene::Scene& scene, const std::string& agent, const std::string& target,
                                const std::string& at = "");

// The agent's facing on the floor, radians from +z toward +x: the scene's `facing`, or toward
// the group's centre (for two agents, the other agent).
double facingHeading(const scene::Scene& scene, const std::string& agent);

// How long the move to a target takes, seconds: larger shifts take longer.
double gazeMoveDuration(const std::string& from, const std::string& to);

}  // namespace animconv::behavior
