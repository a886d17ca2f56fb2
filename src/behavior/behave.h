#pragma once
// The behave stage (§4.2-4.10): every agent's timed behaviour on the speech clock. Each
// generator (gestures, and face, gaze, head) adds its part of the Score.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "behavior/score.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::behavior {

struct BehaveOptions {
  // Data files; by default models/gestures.json and models/motion-limits.json (core/model_files.h).
  std::optional<std::filesystem::path> gestureDictionary;
  std::optional<std::filesystem::path> motionLimits;
  // The handshapes animate knows (models/handshapes.json): when given, a pose naming another is
  // an error located in the gesture dictionary or the motion limits, not in score.json later.
  HandshapeNames handshapes;
  // When set, each PaT-Net scheduler writes its transitions there (gestures.tsv, ...).
  std::optional<std::filesystem::path> traceDir;
};

Score behave(const scene::Scene& scene, const speech::Timeline& timeline, const BehaveOptions& options);

// Reads what behave will read besides speech.json (the gesture dictionary, the motion limits,
// the visemes, the gaze tables against the agents' roles and own tables, the emblems' action
// units), for `animconv check`: each problem is the error behave would give. `phoneSets`: the
// phones of each Festival phone set the voices speak (speech::phoneSetsOf), which the lips'
// tables must cover.
// `handshapes`: as BehaveOptions::handshapes.
void checkInputs(const scene::Scene& scene, const std::map<std::string, std::vector<std::string>>& phoneSets = {},
                 const HandshapeNames& handshapes = {});

}  // namespace animconv::behavior
