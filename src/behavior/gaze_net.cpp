#include "behavior/gaze_net.h"

#include <fmt/format.h>

#include "behavior/gaze_feedback.h"
#include "behavior/gaze_targets.h"
#include "behavior/head_nod.h"
#include "patnet/scheduler.h"

namespace animconv::behavior {

GazeNet::GazeNet(DyadFloor& floor, std::string agent)
    : patnet::Net("gaze-net:" + agent), floor_(floor), agent_(std::move(agent)) {
  // The root and the phoneme clock.
  node("root");
  node("next-phoneme", &GazeNet::nextPhoneme);
  node("turn-change", &GazeNet::turnChange);
  // A bystander's look at the turn's start (group only).
  node("bystander", [this] { decision_ = "bystander"; });
  node("bystander-looks-at-speaker", [this] { gazeAt("other", event().speaker); });
  node("bystander-looks-at-addressee", [this] { gazeAt("other", event().listener); });
  setInitial("next-phoneme");
  // The four dialogic functions (§4.7) and their nodes.
  node("planning", [this] { planned_ = true; });
  node("comment", [this] { commented_ = true; });
  node("control", [this] { controlled_ = true; });
  node("feedback", [this] {
    fedBack_ = true;
    invoke<FeedbackNet>(floor_, agent_, index_, turn_);
  });
  for (const char* d : {"short-turn", "beginning-of-turn", "question", "answer", "end-of-turn", "turn-request"})
    node(d, [this, d] { decision_ = d; });
  // The first accent of a turn is for the addressee; the glances come after it.
  node("accent", [this] {
    decision_ = "accent";
    declareAccent(accents_++ > 0);
  });
  // Leaves: the actions.
  node("speaker-gazes-at-listener", [this] { gazeAt("other", partner()); });
  node("speaker-gazes-at-next-speaker", [this] { gazeAt("other", yieldsTo()); });
  node("speaker-gazes-away", [this] { gazeAt(turn_ % 2 ? "away-right" : "away-left", ""); });
  node("speaker-gazes-at-listener-and-nods", [this] {
    if (!yieldingNow()) gazeAt("other", partner());
    headNod(true);
  });
  node("speaker-glances-at-bystander-and-nods", [this] {
    if (!yieldingNow()) glanceAtBystander();
    headNod(true);
  });
  node("speaker-looks-up", [this] { gazeAt("up", partner()); });
  node("listener-gazes-at-speaker", [this] { gazeAt("other", partner()); });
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
  arc("turn-change", "bystander", [this] { return bystander(); }, "neither speaker nor addressee");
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
  for (const char* leaf : {"speaker-gazes-at-listener", "speaker-gazes-at-next-speaker", "speaker-gazes-away",
                           "speaker-gazes-at-listener-and-nods", "speaker-glances-at-bystander-and-nods",
                           "speaker-looks-up", "listener-gazes-at-speaker", "bystander-looks-at-speaker",
                           "bystander-looks-at-addressee"})
    always(leaf, "root");
}

std::string GazeNet::partner() const {
  if (!speaking()) return event().speaker;
  if (!event().listener.empty()) return event().listener;
  return floor_.scene->others(agent_).front()->name;
}

std::string GazeNet::yieldsTo() const {
  const std::string& next = event().nextSpeaker;
  return !next.empty() && next != agent_ ? next : partner();
}

std::vector<std::string> GazeNet::bystanders() const {
  std::vector<std::string> out;
  for (const auto& a : floor_.scene->agents)
    if (a.name != event().speaker && a.name != event().listener) out.push_back(a.name);
  return out;
}

// The last accent is also where the speaker yields the floor: in a group the look at the
// next speaker chosen there is not undone by the accent's look on the same phoneme.
bool GazeNet::yieldingNow() const {
  const auto& shifts = floor_.gaze.at(agent_);
  return group() && shifts.back().node == "end-of-turn" && shifts.back().start >= now() - 1e-9;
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
// In a group a bystander's listener nodes take the bystanders' table (dyad.h), and the
// speaker's accent look is shared between the addressee and the bystanders.
void GazeNet::turnChange() {
  turn_ = event().turn;
  const NodeProbabilities p = floor_.model->nodeProbabilities(event().speaker, event().listener);
  const BystanderTable& by = floor_.model->bystanders();
  const bool s = speaking(), b = bystander();
  const bool requestsTurn = event().nextSpeaker == agent_;
  declareDecision("short-turn", s ? p.shortTurnSpeaker : b ? by.looksAtSpeaker : p.shortTurnListener,
                  s ? "speaker-gazes-at-listener" : "listener-gazes-at-speaker");
  declareDecision("beginning-of-turn", p.beginningOfTurn, "speaker-gazes-away");
  accent_ = p.accent;
  accents_ = 0;
  declareAccent(false);
  declareDecision("question", s ? p.question : b ? by.looksAtSpeaker : p.questionListener,
                  s ? "speaker-looks-up" : "listener-gazes-at-speaker");
  declareDecision("answer", p.answer, "speaker-gazes-away");
  declareDecision("end-of-turn", p.endOfTurn, group() ? "speaker-gazes-at-next-speaker" : "speaker-gazes-at-listener");
  declareDecision("turn-request", b && !requestsTurn ? by.looksAtSpeaker : p.turnRequest, "listener-gazes-at-speaker");
  if (b) {
    clearArcs("bystander");
    probable("bystander", "bystander-looks-at-speaker", by.looksAtSpeaker, "perform");
    probable("bystander", "bystander-looks-at-addressee", 1 - by.looksAtSpeaker, "skip");
  }
  if (group() && !b) turnToPartner();
}

// In a group the speaker's look on an accent after the turn's first is shared between the
// addressee and the bystanders (dyad.h).
void GazeNet::declareAccent(bool mayGlance) {
  if (!mayGlance || !group() || !speaking() || bystanders().empty()) {
    declareDecision("accent", accent_, "speaker-gazes-at-listener-and-nods");
    return;
  }
  const double glance = floor_.model->bystanders().speakerGlances;
  clearArcs("accent");
  probable("accent", "speaker-gazes-at-listener-and-nods", accent_ * (1 - glance), "perform, at the addressee");
  probable("accent", "speaker-glances-at-bystander-and-nods", accent_ * glance, "perform, at a bystander");
  probable("accent", "root", 1 - accent_, "skip");
}

// The speaker and the addressee face each other from the turn's start: one who looks at a
// third agent turns to its partner (never in a dyad, where the other is the partner).
void GazeNet::turnToPartner() {
  const auto& shifts = floor_.gaze[agent_];
  if (shifts.empty()) return;
  const GazeShift& g = shifts.back();
  if ((g.target != "other" && g.target != "up") || g.at == partner()) return;
  decision_ = "turn-start";
  gazeAt("other", partner());
}

// The glance goes to each bystander in turn.
void GazeNet::glanceAtBystander() {
  const std::vector<std::string> others = bystanders();
  gazeAt("other", others[static_cast<size_t>(glances_++) % others.size()]);
}

void GazeNet::declareDecision(const std::string& node, double p, const std::string& action) {
  clearArcs(node);
  probable(node, action, p, "perform");
  probable(node, "root", 1 - p, "skip");
}

// A gaze shift holds until another action changes it (§4.10).
void GazeNet::gazeAt(const std::string& target, const std::string& at) {
  behavior::gazeAt(floor_, agent_, target, now(), decision_, at);
}
void GazeNet::headNod(bool accent) { behavior::headNod(floor_, agent_, accent, now()); }

void gazeAt(DyadFloor& floor, const std::string& agent, const std::string& target, double time,
            const std::string& node, const std::string& at) {
  auto& shifts = floor.gaze[agent];
  const std::string current = shifts.empty() ? "" : shifts.back().target;
  const std::string recordedAt = floor.scene->agents.size() > 2 && (target == "other" || target == "up") ? at : "";
  if (current == target && (shifts.empty() || shifts.back().at == recordedAt)) return;
  GazeShift g;
  g.start = time;
  // Another agent's eyes are a larger shift than the same agent's.
  g.duration = current == target ? gazeMoveDuration("", target) : gazeMoveDuration(current, target);
  g.target = target;
  g.point = gazePoint(*floor.scene, agent, target, recordedAt);
  g.node = node;
  g.at = recordedAt;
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
  // With more than two agents everyone starts looking at the first speaker, who looks at its addressee.
  const bool group = scene.agents.size() > 2;
  for (const auto& a : scene.agents) {
    GazeShift g;
    g.target = "other";
    g.duration = 0;
    if (group && !t.turns.empty())
      g.at = a.name != t.turns.front().speaker ? t.turns.front().speaker : t.turns.front().addressee;
    if (group && g.at.empty()) g.at = scene.others(a.name).front()->name;
    g.point = gazePoint(scene, a.name, "other", g.at);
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
