#include "behavior/parse_net.h"

#include <algorithm>

#include <fmt/format.h>

#include "behavior/beat_net.h"
#include "behavior/gesture_spec.h"
#include "patnet/scheduler.h"

namespace animconv::behavior {

ParseNet::ParseNet(GestureBoard& board, const speech::Timeline& timeline, double gestureRate)
    : Net("parse-net:" + board.agent), board_(board), timeline_(timeline), rate_(gestureRate) {
  node("next-turn", &ParseNet::nextTurn);
  node("listen", &ParseNet::listen);
  node("read-turn", &ParseNet::readTurn);
  node("next-call", &ParseNet::nextCall);
  node("skip", &ParseNet::skip);
  node("dispatch");
  node("beat", &ParseNet::invokeBeat);
  node("await-hold", &ParseNet::awaitHold);
  node("coarticulate", &ParseNet::coarticulate);
  node("release", &ParseNet::release);
  node("gesture", &ParseNet::invokeGesture);
  node("end-of-utterance", &ParseNet::endOfUtterance);
  node("cut-off", &ParseNet::cutOff);
  node("done");
  arc("next-turn", "done", &ParseNet::noMoreTurns, "no more turns");
  arc("next-turn", "listen", &ParseNet::listening, "the other speaks: listeners do not gesture");
  always("next-turn", "read-turn", "its turn to speak");
  always("listen", "next-turn", "the other's turn is over");
  always("read-turn", "next-call", "gestures specified and timed");
  arc("next-call", "end-of-utterance", &ParseNet::noMoreCalls, "end of the utterance");
  arc("next-call", "dispatch", &ParseNet::performsEveryGesture, "gestureRate 1");
  probable("next-call", "dispatch", std::clamp(gestureRate, 0.0, 1.0), "performed (gestureRate)");
  probable("next-call", "skip", 1.0 - std::clamp(gestureRate, 0.0, 1.0), "not performed (gestureRate)");
  always("skip", "next-call");
  arc("dispatch", "beat", &ParseNet::isBeat, "a beat");
  arc("dispatch", "await-hold", &ParseNet::stackTopActive, "a gesture while another is up");
  always("dispatch", "gesture", "a gesture, hands free");
  always("beat", "next-call", "beat-net built");
  arc("await-hold", "coarticulate", &ParseNet::coarticulates, "the next gesture of the utterance follows");
  always("await-hold", "release", "a long pause before the next: rest between them");
  always("coarticulate", "gesture");
  always("release", "gesture", "the held gesture has relaxed");
  always("gesture", "next-call", "gest-net built");
  arc("end-of-utterance", "cut-off", &ParseNet::someStillRunning, "the next turn begins");
  always("end-of-utterance", "next-turn", "hands at rest");
  always("cut-off", "next-turn");
}

// The gesture the hands are in: the latest on the stack that neither finished nor went
// into another (co-articulated ones stay on the stack until the utterance ends).
GestNet* ParseNet::top() {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it)
    if (!(*it)->done() && !(*it)->record().coarticulated) return *it;
  return nullptr;
}

bool ParseNet::stackTopActive() { return top() != nullptr; }

// Within an utterance a held gesture goes straight into the next one (§4.4: gest-nets wait
// for parse-net, which relaxes only the last gesture of the utterance), unless the hands
// would hold still longer than maxHold; and always when there is no time to rest between.
bool ParseNet::coarticulates() {
  const GestNet* held = top();
  const PlannedGesture& next = current();
  const double hold = std::max(0.0, next.phases.start - held->record().phases.strokeEnd);
  const double gap = next.phases.strokeStart - held->record().phases.strokeEnd;
  const double rest = held->plan().relaxationFull + board_.limits->restDwell + next.preparationFull;
  if (gap < rest) {
    why_ = fmt::format("{:.2f} s to its stroke, a rest between them needs {:.2f} s", gap, rest);
    return true;
  }
  if (hold <= board_.dictionary->maxHold) {
    why_ = fmt::format("held {:.2f} s within the utterance", hold);
    return true;
  }
  return false;
}

bool ParseNet::someStillRunning() {
  return std::any_of(turnNets_.begin(), turnNets_.end(), [](const patnet::Net* n) { return !n->done(); });
}

void ParseNet::nextTurn() {
  if (started_) ++turn_;
  started_ = true;
}

void ParseNet::listen() { sleepUntil(timeline_.turns[turn_].end); }

void ParseNet::readTurn() {
  const speech::Turn& turn = timeline_.turns[turn_];
  window_ = speakingWindow(timeline_, turn_);
  std::vector<PlannedGesture> plans =
      planGestures(turn, specifyGestures(turn, *board_.dictionary, &board_.pointing), *board_.dictionary, *board_.limits, window_);
  std::stable_partition(plans.begin(), plans.end(), [](const PlannedGesture& g) { return g.call.type == "beat"; });
  plans_ = std::move(plans);
  next_ = 0;
  stack_.clear();
  turnNets_.clear();
  from_.clear();
}

// Beat-nets are built as the words are read and sleep until their syllable; a gest-net is
// built when its preparation is due, so that it starts from wherever the hands are then.
void ParseNet::nextCall() {
  if (noMoreCalls() || isBeat()) return;
  sleepUntil(std::max(now(), current().phases.start));
}

void ParseNet::skip() { ++next_; }

void ParseNet::invokeBeat() {
  turnNets_.push_back(&invoke<BeatNet>(board_, current()));
  ++next_;
}

void ParseNet::awaitHold() { waitOn(top()->heldSemaphore()); }

void ParseNet::coarticulate() {
  GestNet* held = top();
  const PlannedGesture& next = current();
  held->command(GestCommand::Coarticulate, *this,
                fmt::format("the {} on '{}' ({})", next.call.type, next.words.front().text, why_));
  from_ = "'" + held->plan().words.front().text + "'";
}

void ParseNet::release() {
  GestNet* held = top();
  held->command(GestCommand::Relax, *this);
  waitFor(*held);
}

void ParseNet::invokeGesture() {
  auto& net = invoke<GestNet>(board_, current(), from_);
  from_.clear();
  stack_.push_back(&net);
  turnNets_.push_back(&net);
  ++next_;
}

// All but the top of the stack exit without relaxation; the top relaxes (§4.4).
void ParseNet::endOfUtterance() {
  GestNet* last = top();
  for (GestNet* g : stack_)
    if (!g->done() && g != last) g->command(GestCommand::Exit, *this);
  if (last) last->command(GestCommand::Relax, *this);
  stack_.clear();
  const double latest = window_.latest;
  waitUntil([this, latest] { return !someStillRunning() || now() >= latest - 1e-9; },
            "the turn's gestures to finish");
}

// Safety net: nothing may still move when the next speaker begins.
void ParseNet::cutOff() {
  for (patnet::Net* n : turnNets_)
    if (!n->done()) kill(*n);
}

}  // namespace animconv::behavior
