#include "behavior/gaze_feedback.h"

#include <algorithm>
#include <tuple>

namespace animconv::behavior {

namespace {
constexpr double kGiveUp = 0.6;  // seconds after a pause's end: the other net did not take part
}

FeedbackNet::FeedbackNet(DyadFloor& floor, std::string agent, size_t pause, int turn)
    : patnet::Net("feedback-net:" + agent), floor_(floor), agent_(std::move(agent)), pause_(pause), turn_(turn) {
  const NodeProbabilities p = nodeProbabilitiesFor();
  auto decide = [this](const char* d) { return [this, d] { decision_ = d; }; };
  // The nodes: the speaker's side, then the listener's.
  node("feedback");
  setInitial("feedback");
  node("within-turn", decide("within-turn"));
  node("speaker-signals", [this] {
    gazeAt(floor_, agent_, "other", now(), decision_, event().listener);
    floor_.feedback[pause_] = {true, true, now(), false, 0};
  });
  node("no-signal", [this] { floor_.feedback[pause_] = {true, false, now(), false, 0}; });
  node("await-back-channel", &FeedbackNet::awaitBackChannel);
  node("continuation", decide("continuation"));
  node("speaker-gazes-away",
       [this] { gazeAt(floor_, agent_, turn_ % 2 ? "away-right" : "away-left", now(), decision_); });
  node("done");  // final: the net exits
  node("await-signal", &FeedbackNet::awaitSignal);
  node("listener-looks-back", [this] { gazeAt(floor_, agent_, "other", now(), decision_, event().speaker); });
  node("back-channel-nod");
  node("listener-nods", [this] { headNod(floor_, agent_, false, now()); });
  node("back-channel-over", [this] {  // final
    auto& f = floor_.feedback[pause_];
    f.answered = true;
    f.answeredTime = now();
  });

  arc("feedback", "within-turn", [this] { return speaking(); }, "speaker in a pause");
  always("feedback", "await-signal", "listener in the speaker's pause");
  // The speaker: within-turn signal, then continuation (§4.7).
  probable("within-turn", "speaker-signals", p.withinTurn, "perform");
  probable("within-turn", "no-signal", 1 - p.withinTurn, "skip");
  always("speaker-signals", "await-back-channel");
  always("no-signal", "await-back-channel", "no within-turn signal: straight on");
  always("await-back-channel", "continuation");
  probable("continuation", "speaker-gazes-away", p.continuation, "perform");
  probable("continuation", "done", 1 - p.continuation, "skip");
  always("speaker-gazes-away", "done");
  // The listener: back-channel after the speaker's signal, rarer without one (§4.7).
  for (const auto& [n, look, nodP] : {std::tuple{"back-channel", p.backChannel, p.backChannelNod},
                                      std::tuple{"back-channel-unsignalled", p.backChannelUnsignalled,
                                                 p.backChannelNodUnsignalled}}) {
    const double nodProbability = nodP;
    node(n, [this, d = std::string(n), nodProbability] {
      decision_ = d;
      clearArcs("back-channel-nod");
      probable("back-channel-nod", "listener-nods", nodProbability, "perform");
      probable("back-channel-nod", "back-channel-over", 1 - nodProbability, "skip");
    });
    probable(n, "listener-looks-back", look, "perform");
    probable(n, "back-channel-nod", 1 - look, "skip");
  }
  arc("await-signal", "back-channel", [this] { return floor_.feedback[pause_].signalled; }, "the speaker looked");
  always("await-signal", "back-channel-unsignalled", "the speaker gave no signal");
  always("listener-looks-back", "back-channel-nod");
  always("listener-nods", "back-channel-over");
}

// The turn's probabilities; a bystander of a group (dyad.h) looks back and nods by the
// bystanders' table, less likely without a signal in the same ratio as the addressee.
NodeProbabilities FeedbackNet::nodeProbabilitiesFor() const {
  NodeProbabilities p = floor_.model->nodeProbabilities(event().speaker, event().listener);
  const bool bystander = !speaking() && event().listener != agent_ && floor_.scene->agents.size() > 2;
  if (!bystander) return p;
  const BystanderTable& by = floor_.model->bystanders();
  const double unsignalled = p.backChannel > 0 ? p.backChannelUnsignalled / p.backChannel : 0;
  p.backChannel = by.backChannel;
  p.backChannelUnsignalled = std::min(1.0, by.backChannel * unsignalled);
  p.backChannelNod = by.backChannelNod;
  p.backChannelNodUnsignalled = std::min(1.0, by.backChannelNod * unsignalled);
  return p;
}

// "The final step ... is reached after some delay" (§4.8): the continuation waits for the
// listener's back-channel, or gives up when the listener took no part.
void FeedbackNet::awaitBackChannel() {
  const double giveUp = event().end + kGiveUp;
  waitUntil([this, giveUp] {
    const auto& f = floor_.feedback[pause_];
    return (f.answered && now() >= f.answeredTime + kContinuationDelay) || now() >= giveUp;
  }, "the listener's back-channel");
}

// "After a delay (0.2 sec.)" the listener may look back and/or nod (§4.8).
void FeedbackNet::awaitSignal() {
  const double giveUp = event().end + kGiveUp;
  waitUntil([this, giveUp] {
    const auto& f = floor_.feedback[pause_];
    return (f.decided && now() >= f.signalTime + (f.signalled ? kBackChannelDelay : 0)) || now() >= giveUp;
  }, "the speaker's within-turn signal");
}

}  // namespace animconv::behavior
