#pragma once
// The feedback sub-network of the gaze net (§4.7, §4.8) as a net of its own: the gaze net
// invokes it at a within-turn pause and goes on taking phonemes, so the 0.2 s the exchange
// lasts never swallows a phoneme (the gaze net is entered at every phoneme, §4.10). The
// speaker's instance decides the within-turn signal and, once the listener's back-channel is
// over, the continuation signal; the listener's instance waits for the speaker's decision and
// then looks back and/or nods, less likely when no signal was given. In a group the speaker
// signals to the addressee, and every listener (addressee and bystanders) may answer it.
#include <string>

#include "behavior/gaze_net.h"
#include "patnet/net.h"

namespace animconv::behavior {

class FeedbackNet : public patnet::Net {
 public:
  FeedbackNet(DyadFloor& floor, std::string agent, size_t pause, int turn);

 private:
  const GazeEvent& event() const { return floor_.events[pause_]; }
  bool speaking() const { return event().speaker == agent_; }
  NodeProbabilities nodeProbabilitiesFor() const;
  void awaitBackChannel();
  void awaitSignal();

  DyadFloor& floor_;
  std::string agent_;
  size_t pause_;
  int turn_;
  std::string decision_;
};

}  // namespace animconv::behavior
