#include "behavior/beat_net.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace animconv::behavior {

BeatNet::BeatNet(GestureBoard& board, PlannedGesture plan)
    : Net("beat-net:" + (plan.words.empty() ? plan.call.conceptName : plan.words.front().text)),
      board_(board),
      plan_(std::move(plan)),
      record_(board.add(plan_)) {
  node("await", &BeatNet::await);
  node("lift", &BeatNet::lift);
  node("superimpose", [this] { rideOn(*host_); });
  node("beat", &BeatNet::beat);
  node("back", &BeatNet::back);
  node("done", &BeatNet::done);
  node("abort", &BeatNet::abort);
  arc("await", "abort", &BeatNet::planAborted, "no time for a beat");
  always("await", "lift", "its syllable is near");
  arc("lift", "superimpose", &BeatNet::superimposes, "the hands are in a gesture");
  always("lift", "beat", "hands free");
  always("superimpose", "beat", "riding on the gesture");
  always("beat", "back", "down on the stressed syllable");
  always("back", "done", "back up");
}

// Built by parse-net as it reads the turn; sleeps until its beat's preparation.
void BeatNet::await() { sleepUntil(plan_.phases.start); }

void BeatNet::lift() {
  host_ = board_.liveGesture();
  board_.gestures[record_].phases.start = now();
  sleepUntil(plan_.phases.ready);
}

// The beat takes the host's hand where the host's stroke has it at the beat's peak and
// moves it down a step and back, the wrist flexing down.
void BeatNet::rideOn(const Gesture& host) {
  Gesture& g = board_.gestures[record_];
  g.superimposedOn = host.id;
  const bool right = usesRight(host.hands);
  g.hands = right ? "right" : "left";
  const double span = std::max(1e-6, host.phases.strokeEnd - host.phases.strokeStart);
  const double at = std::clamp((plan_.phases.stroke - host.phases.strokeStart) / span, 0.0, 1.0);
  const StrokeKey* nearest = &host.trajectory.front();
  HandPose pose = right ? *host.trajectory.front().right : *host.trajectory.front().left;
  for (const StrokeKey& k : host.trajectory) {
    const auto& p = right ? k.right : k.left;
    if (p && std::abs(k.at - at) <= std::abs(nearest->at - at)) {
      nearest = &k;
      pose = *p;
    }
  }
  HandPose down = pose;
  const auto h = std::find(kHeights.begin(), kHeights.end(), pose.height);
  if (h != kHeights.end() && h + 1 != kHeights.end()) down.height = *(h + 1);
  down.fingers = "forward-down";
  g.trajectory.clear();
  for (auto [key, p] : {std::pair{0.0, pose}, std::pair{0.5, down}, std::pair{1.0, pose}}) {
    StrokeKey k;
    k.at = key;
    (right ? k.right : k.left) = p;
    g.trajectory.push_back(k);
  }
  addReason(plan_, "superimposed on the " + host.type + " of '" + host.conceptName + "'");
  g.reason = plan_.reason;
}

void BeatNet::beat() {
  Gesture& g = board_.gestures[record_];
  g.phases.ready = now();
  g.phases.strokeStart = now();
  g.phases.stroke = plan_.phases.stroke;
  sleepUntil(plan_.phases.strokeEnd);
}

void BeatNet::back() {
  Gesture& g = board_.gestures[record_];
  g.phases.strokeEnd = now();
  g.phases.relax = std::max(now(), plan_.phases.relax);
  sleepUntil(std::max(now(), plan_.phases.end));
}

void BeatNet::done() { board_.gestures[record_].phases.end = now(); }

void BeatNet::abort() { board_.gestures[record_].aborted = true; }

void BeatNet::onKilled(const std::string& node, bool inAction) {
  Gesture& g = board_.gestures[record_];
  g.phases.end = now();
  addReason(plan_, fmt::format("cut off at {:.2f} s during '{}'", now(), node));
  g.reason = plan_.reason;
}

}  // namespace animconv::behavior
