#include "behavior/gesture_board.h"

#include <fmt/format.h>

namespace animconv::behavior {

size_t GestureBoard::add(const PlannedGesture& plan) {
  Gesture g;
  g.id = fmt::format("{}-{}", agent, gestures.size());
  g.type = plan.call.type;
  g.conceptName = plan.call.conceptName;
  static_cast<GesturePerformance&>(g) = plan;
  gestures.push_back(std::move(g));
  live.push_back(false);
  return gestures.size() - 1;
}

const Gesture* GestureBoard::liveGesture() const {
  for (size_t i = gestures.size(); i-- > 0;)
    if (live[i]) return &gestures[i];
  return nullptr;
}

}  // namespace animconv::behavior
