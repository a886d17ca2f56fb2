#pragma once
// gest-net (§4.4): performs one iconic, metaphoric or deictic gesture: preparation, stroke,
// then it pauses and awaits parse-net's command: relax, co-articulate into the next gesture
// (its relaxation and the next one's preparation become one), or exit without relaxation at
// the end of the utterance. Before preparing it checks the time left against the figure's
// limits: a gesture with too little time is foreshortened (compressed, or made smaller so
// the hands can reach it) or aborted.
#include <deque>
#include <string>

#include "behavior/gesture_board.h"
#include "behavior/gesture_timing.h"
#include "patnet/net.h"

namespace animconv::behavior {

enum class GestCommand { Relax, Coarticulate, Exit };

class GestNet : public patnet::Net {
 public:
  GestNet(GestureBoard& board, PlannedGesture plan, std::string coarticulatedFrom = "");

  const PlannedGesture& plan() const { return plan_; }
  const Gesture& record() const { return board_.gestures[record_]; }
  std::string heldSemaphore() const { return semaphore("held"); }
  // From parse-net: what to do once the stroke is over. `next` names the gesture it goes into.
  void command(GestCommand c, const patnet::Net& by, std::string next = "");

 protected:
  // Conditions.
  bool planAborted() { return plan_.aborted; }
  bool tooLittleTime();
  bool outOfReach();
  bool shortOfFull();
  bool commanded(GestCommand c) const { return !commands_.empty() && commands_.front().first == c; }
  // Actions.
  void prepare();
  void foreshorten();
  void compress();
  void preparation();
  void stroke();
  void hold();
  void retract();
  void relaxation();
  void rest();
  void coarticulate();
  void abort();
  void onKilled(const std::string& node, bool inAction) override;

 private:
  std::string semaphore(const char* what) const;
  Gesture& rec() { return board_.gestures[record_]; }
  double neededPreparation() const;

  GestureBoard& board_;
  PlannedGesture plan_;
  size_t record_;
  std::string from_;                     // the gesture it is prepared from, if co-articulated
  HandState start_;                      // where the hands were when it began
  std::deque<std::pair<GestCommand, std::string>> commands_;
  std::string abortReason_;
};

}  // namespace animconv::behavior
