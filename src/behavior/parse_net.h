#pragma once
// parse-net (§4.4, Figure 3): one per agent. It reads the speech timeline turn by turn;
// utterance barriers give each gesture its envelope and say who is gesturing (a listener
// does not). For each gesture the symbolic specification calls for it instantiates a
// beat-net or a gest-net. Gest-nets wait after their stroke; parse-net then either lets the
// held gesture co-articulate into the next one (no relaxation between them) or tells it to
// relax. At the end of the utterance every gesture on its stack but the top exits without
// relaxation, and the top relaxes arms, hands and wrists.
#include <string>
#include <vector>

#include "behavior/gest_net.h"
#include "behavior/gesture_board.h"
#include "behavior/gesture_timing.h"
#include "patnet/net.h"
#include "speech/timeline.h"

namespace animconv::behavior {

class ParseNet : public patnet::Net {
 public:
  // gestureRate: the agent's probability of performing a called-for gesture (personality).
  ParseNet(GestureBoard& board, const speech::Timeline& timeline, double gestureRate);

 protected:
  // Conditions.
  bool noMoreTurns() { return turn_ >= timeline_.turns.size(); }
  bool listening() { return timeline_.turns[turn_].speaker != board_.agent; }
  bool noMoreCalls() { return next_ >= plans_.size(); }
  bool performsEveryGesture() { return rate_ >= 1.0; }
  bool isBeat() { return current().call.type == "beat"; }
  bool stackTopActive();
  bool coarticulates();
  bool someStillRunning();
  // Actions.
  void nextTurn();
  void listen();
  void readTurn();
  void nextCall();
  void skip();
  void invokeBeat();
  void awaitHold();
  void coarticulate();
  void release();
  void invokeGesture();
  void endOfUtterance();
  void cutOff();

 private:
  const PlannedGesture& current() const { return plans_[next_]; }
  GestNet* top();

  GestureBoard& board_;
  const speech::Timeline& timeline_;
  double rate_;
  size_t turn_ = 0;
  bool started_ = false;
  SpeakingWindow window_;
  std::vector<PlannedGesture> plans_;    // beats first (built ahead), then gestures by start
  size_t next_ = 0;
  std::vector<GestNet*> stack_;
  std::vector<patnet::Net*> turnNets_;
  std::string from_;                     // the held gesture the next one is prepared from
  std::string why_;                      // why the held gesture co-articulates
};

}  // namespace animconv::behavior
