#include "behavior/gest_net.h"

#include <algorithm>

#include <fmt/format.h>

#include "patnet/scheduler.h"

namespace animconv::behavior {

GestNet::GestNet(GestureBoard& board, PlannedGesture plan, std::string coarticulatedFrom)
    : Net("gest-net:" + plan.call.conceptName),
      board_(board),
      plan_(std::move(plan)),
      record_(board.add(plan_)),
      from_(std::move(coarticulatedFrom)) {
  node("prepare", &GestNet::prepare);
  node("foreshorten", &GestNet::foreshorten);
  node("compress", &GestNet::compress);
  node("preparation", &GestNet::preparation);
  node("stroke", &GestNet::stroke);
  node("hold", &GestNet::hold);
  node("retract", &GestNet::retract);
  node("relaxation", &GestNet::relaxation);
  node("rest", &GestNet::rest);
  node("coarticulate", &GestNet::coarticulate);
  node("exit-without-relaxation");
  node("abort", &GestNet::abort);
  arc("prepare", "abort", &GestNet::planAborted, "no time left in the turn");
  arc("prepare", "abort", &GestNet::tooLittleTime, "too little time to prepare");
  arc("prepare", "foreshorten", &GestNet::outOfReach, "the hands cannot reach the stroke in time");
  arc("prepare", "compress", &GestNet::shortOfFull, "less time than a full preparation");
  always("prepare", "preparation", "time enough");
  arc("foreshorten", "abort", &GestNet::outOfReach, "still out of reach");
  always("foreshorten", "preparation", "within reach");
  always("compress", "preparation");
  always("preparation", "stroke", "ready");
  always("stroke", "hold", "stroke done");
  arc("hold", "coarticulate", [this] { return commanded(GestCommand::Coarticulate); }, "parse-net: co-articulate");
  arc("hold", "retract", [this] { return commanded(GestCommand::Relax); }, "parse-net: relax");
  arc("hold", "exit-without-relaxation", [this] { return commanded(GestCommand::Exit); }, "parse-net: exit");
  always("retract", "relaxation", "time to relax");
  always("relaxation", "rest", "relaxed");
  arc("coarticulate", "exit-without-relaxation", [this] { return commanded(GestCommand::Exit); },
      "parse-net: end of utterance, exit without relaxation");
}

std::string GestNet::semaphore(const char* what) const { return board_.gestures[record_].id + "/" + what; }

void GestNet::command(GestCommand c, const patnet::Net& by, std::string next) {
  commands_.emplace_back(c, std::move(next));
  scheduler().signal(semaphore("command"), &by);
}

double GestNet::neededPreparation() const {
  const double metres = travelTo(start_, plan_.trajectory.front(), plan_.hands, *board_.limits, board_.gestureSpace);
  return std::max(board_.limits->minPreparation, board_.limits->seconds(metres));
}

bool GestNet::tooLittleTime() {
  const double available = plan_.phases.ready - now();
  if (available < board_.limits->minPreparation) {
    abortReason_ = fmt::format("aborted: {:.2f} s to prepare, the figure needs at least {:.2f} s", std::max(0.0, available),
                               board_.limits->minPreparation);
    return true;
  }
  if (plan_.phases.strokeEnd - plan_.phases.strokeStart < board_.limits->minStroke) {
    abortReason_ = "aborted: too little time for the stroke";
    return true;
  }
  return false;
}

bool GestNet::outOfReach() {
  const bool out = plan_.phases.ready - now() < neededPreparation() - 1e-9;
  if (out)
    abortReason_ = fmt::format("aborted: the hands cannot reach the stroke in {:.2f} s even when it is made smaller",
                               plan_.phases.ready - now());
  return out;
}

bool GestNet::shortOfFull() { return plan_.phases.ready - now() < plan_.preparationFull - 1e-9; }

void GestNet::prepare() {
  start_ = board_.hands;
  rec().phases.start = now();
  board_.live[record_] = true;
  if (!from_.empty()) addReason(plan_, "prepared straight from the held " + from_ + " gesture");
  rec().reason = plan_.reason;
}

// The gesture made smaller: its poses pulled toward where the hands are, a step at a time
// (§4.5: the figure "may mute motions or positionings because it cannot achieve them in time").
void GestNet::foreshorten() {
  const double available = plan_.phases.ready - now();
  for (int step = 1; step <= 2 && outOfReach(); ++step) {
    for (StrokeKey& key : plan_.trajectory) {
      if (key.left) key.left = stepToward(*key.left, start_.left);
      if (key.right) key.right = stepToward(*key.right, start_.right);
    }
  }
  plan_.foreshortened = true;
  addReason(plan_, fmt::format("foreshortened: made smaller to be reached in {:.2f} s", available));
  rec().trajectory = plan_.trajectory;
  rec().foreshortened = true;
  rec().reason = plan_.reason;
}

void GestNet::compress() {
  plan_.foreshortened = true;
  addReason(plan_, fmt::format("foreshortened: preparation compressed to {:.2f} s of {:.2f} s",
                               plan_.phases.ready - now(), plan_.preparationFull));
  rec().foreshortened = true;
  rec().reason = plan_.reason;
}

void GestNet::preparation() { sleepUntil(plan_.phases.ready); }

void GestNet::stroke() {
  rec().phases.ready = now();
  rec().phases.strokeStart = now();
  rec().phases.stroke = plan_.phases.stroke;
  sleepUntil(plan_.phases.strokeEnd);
}

// The pause after the stroke: gest-nets await parse-net's command (§4.4).
void GestNet::hold() {
  rec().phases.strokeEnd = now();
  board_.hands = handsAfter(board_.hands, plan_.trajectory.back());
  signal(semaphore("held"));
  waitOn(semaphore("command"));
}

void GestNet::retract() {
  commands_.pop_front();
  sleepUntil(std::max(now(), plan_.phases.relax));  // hold until the planned relaxation
}

void GestNet::relaxation() {
  rec().phases.relax = now();
  sleepUntil(std::max(now() + board_.limits->minRelaxation, plan_.phases.end));
}

void GestNet::rest() {
  rec().phases.end = now();
  board_.live[record_] = false;
  if (usesLeft(plan_.hands)) board_.hands.left = board_.limits->restLeft;
  if (usesRight(plan_.hands)) board_.hands.right = board_.limits->restRight;
}

// Its relaxation and the next gesture's preparation become one; it stays on parse-net's
// stack until the utterance ends.
void GestNet::coarticulate() {
  const std::string next = commands_.front().second;
  commands_.pop_front();
  rec().phases.relax = now();
  rec().phases.end = now();
  rec().coarticulated = true;
  addReason(plan_, "co-articulated: no relaxation, the hands go straight into " + next);
  rec().reason = plan_.reason;
  board_.live[record_] = false;
  waitOn(semaphore("command"));
}

void GestNet::abort() {
  rec().aborted = true;
  board_.live[record_] = false;
  addReason(plan_, abortReason_.empty() ? "aborted" : abortReason_);
  rec().reason = plan_.reason;
  board_.hands = start_;
}

void GestNet::onKilled(const std::string& node, bool inAction) {
  rec().phases.end = now();
  if (rec().phases.relax > now()) rec().phases.relax = now();
  board_.live[record_] = false;
  addReason(plan_, fmt::format("cut off at {:.2f} s during '{}': the next speaker began", now(), node));
  rec().reason = plan_.reason;
}

}  // namespace animconv::behavior
