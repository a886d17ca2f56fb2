#pragma once
// The gesture generator (§4.4): one parse-net per agent, both on one PaT-Net scheduler over
// the speech clock, each building gest-nets and beat-nets as its agent speaks.
#include <map>
#include <string>
#include <vector>

#include "behavior/gesture_dictionary.h"
#include "behavior/gesture_limits.h"
#include "behavior/score.h"
#include "patnet/trace.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::behavior {

struct GestureResult {
  std::map<std::string, std::vector<Gesture>> gestures;  // per agent, ordered by start
  std::vector<patnet::Transition> trace;
};

// Gesture ids are g-00, g-01, ... in order of start over both agents.
GestureResult generateGestures(const scene::Scene& scene, const speech::Timeline& timeline,
                               const GestureDictionary& dictionary, const GestureLimits& limits);

}  // namespace animconv::behavior
