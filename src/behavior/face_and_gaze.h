#pragma once
// The face, lips, gaze and head parts of the score (§4.6-§4.10), for both agents: the
// facial expression generator (face_signals.h), the lip shapes (lips.h) and the gaze
// PaT-Nets (gaze_net.h). Reads models/visemes.json and models/gaze-defaults.json.
#include <vector>

#include "behavior/score.h"
#include "patnet/trace.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::behavior {

// Fills face, lips, gaze and head of each agent's AgentScore (adding the agent if absent);
// `trace`, when given, receives the gaze nets' transitions.
void generateFaceAndGaze(const scene::Scene& scene, const speech::Timeline& t, Score& score,
                         std::vector<patnet::Transition>* trace = nullptr);

}  // namespace animconv::behavior
