#pragma once
// beat-net (§4.4): one beat, a small movement of the hand down and up on the stressed
// syllable. Beats arise from the rhythm of speaking rather than from meaning, so they have
// their own net; a beat made while the hands are in a representational gesture is
// superimposed on it (the beat on "blank" over the iconic of "check") and rides on that
// gesture's hand position.
#include "behavior/gesture_board.h"
#include "behavior/gesture_timing.h"
#include "patnet/net.h"

namespace animconv::behavior {

class BeatNet : public patnet::Net {
 public:
  BeatNet(GestureBoard& board, PlannedGesture plan);
  const Gesture& record() const { return board_.gestures[record_]; }

 protected:
  void await();
  void lift();
  void beat();
  void back();
  void done();
  void abort();
  bool planAborted() { return plan_.aborted; }
  bool superimposes() { return host_ != nullptr; }
  void onKilled(const std::string& node, bool inAction) override;

 private:
  void rideOn(const Gesture& host);
  GestureBoard& board_;
  PlannedGesture plan_;
  size_t record_;
  const Gesture* host_ = nullptr;
};

}  // namespace animconv::behavior
