#include "behavior/gaze_net.h"

#include <fmt/format.h>

#include "behavior/gaze_feedback.h"
#include "behavior/gaze_targets.h"
#include "behavior/head_nod.h"
#include "patnet/scheduler.h"

namespace animconv::behavior {

GazeNet::GazeNet(DyadFloor& floor, std::string agent)
    : patnet::Net("gaze-net:" + agent), floor_(floor), agent_(std::move(agent)),
      other_(floor.scene->other(agent_).name) {
  // The root and the phoneme clock.
  node("root");
  node("next-phoneme", &GazeNet::nextPhoneme);
  node("turn-change", &GazeNet::turnChange);
  setInitial("next-phoneme");
  // The four dialogic functions (§4.7) and their nodes.
  node("planning", [this] { planned_ = true; });
  node("comment", [this] { commented_ = true; });
  node("control", [this] { controlled_ = true; });
  node("feedback", [this] {
    fedBack_ = true;
    invoke<FeedbackNet>(floor_, agent_, index_, turn_);
  });
  for (const char* d : {"short-turn", "beginning-of-turn", "accent", "question", "answer", "end-of-turn",
                        "turn-request"})
    node(d, [this, d] { decision_ = d; });
  // Leaves: the actions.
  node("speaker-gazes-at-listener", [this] { gazeAt("other"); });
  node("speaker-gazes-away", [this] { gazeAt(turn_ % 2 ? "away-right" : "away-left"); });
  node("speaker-gazes-at-listener-and-nods", [this] { gazeAt("other"); headNod(true); });
  node("speaker-looks-up", [this] { gazeAt("up"); });
  node("listener-gazes-at-speaker", [this] { gazeAt("other"); });
  // Arcs out of the root, tried in order at every phoneme. Control comes before comment so
  // a question's look up on its last syllable is not undone by the end-of-turn gaze that
  // may start on the same phoneme.
  arc("root", "turn-change", [this] { return turnChanged(); }, "a new turn");
  arc("root", "planning", [this] { return planningDue(); }, "planning phase");
  arc("root", "control", [this] { return controlDue(); }, "end of turn");
  arc("root", "comment", [this] { return commentDue(); }, "accent or utterance end");
  arc("root", "feedback", [this] { return feedbackDue(); }, "within-turn pause");
  always("root", "next-phoneme", "nothing more at this phoneme");
  always("next-phoneme", "root", "phoneme");
  always("turn-change", "root", "probabilities set for the new floor holder");

  arc("planning", "short-turn", [this] { return event().shortTurn; }, "turn under 1.5 s");
  arc("planning", "beginning-of-turn", [this] { return speaking() && event().beginningOfTurn; },
      "before the first accent");
  always("planning", "root");
  arc("control", "end-of-turn", [this] { return speaking(); }, "speaker at the last accent");
  arc("control", "turn-request", [this] { return !speaking(); }, "listener at the speaker's last accent");
  arc("comment", "question", [this] { return event().question; }, "last syllable of a question");
  arc("comment", "accent", [this] { return speaking() && event().accent; }, "accented syllable");
  arc("comment", "answer", [this] { return speaking() && event().answer; }, "answer goes on after its first accent");
  always("comment", "root");
  always("feedback", "root", "the feedback net runs beside this one");
  for (const char* leaf : {"speaker-gazes-at-listener", "speaker-gazes-away", "speaker-gazes-at-listener-and-nods",
                           "speaker-looks-up", "listener-gazes-at-speaker"})
    always(leaf, "root");
}

bool GazeNet::turnChanged() const { return event().turn != turn_; }
bool GazeNet::planningDue() const { return !planned_ && (event().shortTurn || event().beginningOfTurn); }
bool GazeNet::controlDue() const { return !controlled_ && event().endOfTurn; }
bool GazeNet::commentDue() const {
  const GazeEvent& e = event();
  return !commented_ && (e.question || e.accent || e.answer);
}
bool GazeNet::feedbackDue() const { return !fedBack_ && event().withinTurnPause; }

// The net is entered at each phoneme (§4.8); phonemes that passed while it was busy with an
// action that takes time are not revisited.
void GazeNet::nextPhoneme() {
  if (started_) ++index_;
  started_ = true;
  while (index_ < floor_.events.size() && floor_.events[index_].time < now() - 1e-9) ++index_;
  if (index_ >= floor_.events.size()) {
    exitNet("end of the conversation");
    return;
  }
  planned_ = commented_ = controlled_ = fedBack_ = false;
  sleepUntil(event().time);
}

// "Probabilities appropriate for each agent given the current role as listener or speaker
// are set for the PaT-Net before it executes. At each turn change, the probabilities change
// values accordingly" (§4.8).
void GazeNet::turnChange() {
  turn_ = event().turn;
  const NodeProbabilities p = floor_.model->nodeProbabilities(event().speaker);
  const bool s = speaking();
  declareDecision("short-turn", s ? p.shortTurnSpeaker : p.shortTurnListener,
                  s ? "speaker-gazes-at-listener" : "listener-gazes-at-speaker");
  declareDecision("beginning-of-turn", p.beginningOfTurn, "speaker-gazes-away");
  declareDecision("accent", p.accent, "speaker-gazes-at-listener-and-nods");
  declareDecision("question", s ? p.question : p.questionListener,
                  s ? "speaker-looks-up" : "listener-gazes-at-speaker");
  declareDecision("answer", p.answer, "speaker-gazes-away");
  declareDecision("end-of-turn", p.endOfTurn, "speaker-gazes-at-listener");
  declareDecision("turn-request", p.turnRequest, "listener-gazes-at-speaker");
}

void GazeNet::declareDecision(const std::string& node, double p, const std::string& action) {
  clearArcs(node);
  probable(node, action, p, "perform");
  probable(node, "root", 1 - p, "skip");
}

// A gaze shift holds until another action changes it (§4.10).
void GazeNet::gazeAt(const std::string& target) { behavior::gazeAt(floor_, agent_, target, now(), decision_); }
void GazeNet::headNod(bool accent) { behavior::headNod(floor_, agent_, accent, now()); }

void gazeAt(DyadFloor& floor, const std::string& agent, const std::string& target, double time,
            const std::string& node) {
  auto& shifts = floor.gaze[agent];
  const std::string current = shifts.empty() ? "" : shifts.back().target;
  if (current == target) return;
  GazeShift g;
  g.start = time;
  g.duration = gazeMoveDuration(current, target);
  g.target = target;
  g.point = gazePoint(*floor.scene, agent, target);
  g.node = node;
  shifts.push_back(g);
}

// A nod is not restarted while the head is still nodding.
void headNod(DyadFloor& floor, const std::string& agent, bool accent, double time) {
  const double amplitude = floor.scene->agent(agent).personality.get("nodAmplitude");
  HeadMove m = nod(accent ? NodFunction::Accent : NodFunction::BackChannel, time, amplitude);
  auto& moves = floor.head[agent];
  if (!moves.empty() && moves.back().end > m.start) return;  // still nodding
  moves.push_back(m);
}

GazeResult runGazeNets(const scene::Scene& scene, const speech::Timeline& t, const DyadModel& model) {
  DyadFloor floor;
  floor.scene = &scene;
  floor.model = &model;
  floor.events = gazeEvents(t);
  for (const auto& a : scene.agents) {
    GazeShift g;
    g.target = "other";
    g.duration = 0;
    g.point = gazePoint(scene, a.name, "other");
    g.node = "initial";
    floor.gaze[a.name].push_back(g);
    floor.head[a.name];
  }
  patnet::Scheduler scheduler(Rng(scene.seed, "gaze"));
  for (const auto& a : scene.agents) scheduler.invoke<GazeNet>(floor, a.name);
  scheduler.run();
  return {std::move(floor.gaze), std::move(floor.head), scheduler.trace()};
}

}  // namespace animconv::behavior
