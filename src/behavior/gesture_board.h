#pragma once
// What an agent's gesture nets share (§4.4): the gestures they have made so far (the
// output, in the order they were made), where the hands were last sent, and the data they
// time themselves by. One board per agent; parse-net, gest-nets and beat-nets all write it.
#include <deque>
#include <map>
#include <string>

#include "behavior/gesture_dictionary.h"
#include "behavior/gesture_hands.h"
#include "behavior/gesture_limits.h"
#include "behavior/gesture_timing.h"
#include "behavior/score.h"

namespace animconv::behavior {

struct GestureBoard {
  std::string agent;
  double gestureSpace = 1;               // the agent's gesture-space scale (§4.5)
  const GestureDictionary* dictionary = nullptr;
  const GestureLimits* limits = nullptr;
  std::deque<Gesture> gestures;          // stable references: nets keep an index
  std::deque<bool> live;                 // a representational gesture the hands are in now
  HandState hands;                       // where the hands were last sent
  std::map<std::string, GesturePrototype> pointing;  // the deictic toward each other agent

  // A new record from a plan; its id is provisional until the score is put together.
  size_t add(const PlannedGesture& plan);
  // The representational gesture the hands are in at this moment, for a beat to ride on.
  const Gesture* liveGesture() const;
};

}  // namespace animconv::behavior
