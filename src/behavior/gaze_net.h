#pragma once
// The GAZE PaT-Net (§4.8, Figure 5), one instance per agent, entered at each phoneme. Its
// four dialogic functions are sub-networks: planning (short-turn, beginning-of-turn),
// comment (accent, question, answer), control (end-of-turn, turn-request) and feedback
// (within-turn, back-channel, continuation; run as a FeedbackNet beside the gaze net). A transition is made on the node whose
// condition is true; the node's probabilistic arcs (from the dyad model, re-set at each turn
// change) decide whether its action is performed; every leaf returns to the root.
// The two agents' nets share a DyadFloor: the listener's feedback net waits for the
// speaker's within-turn decision, and the speaker's continuation for the back-channel.
//
// In a group (dyad.h) each turn's speaker and addressee run these nodes toward each other,
// and the other agents are the turn's bystanders: at the turn's start every agent who looks
// at an agent other than its partner of the turn turns to it (the speaker to the addressee,
// the addressee to the speaker), and a bystander looks at the speaker or at the addressee;
// the speaker's look on an accent may go to a bystander (a glance); the speaker yielding the
// floor looks at the next turn's speaker; a bystander's feedback follows the bystanders' table.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "behavior/dyad.h"
#include "behavior/gaze_segments.h"
#include "behavior/score.h"
#include "patnet/net.h"
#include "patnet/trace.h"
#include "scene/scene.h"

namespace animconv::behavior {

inline constexpr double kBackChannelDelay = 0.2;   // §4.8: "after a delay (0.2 sec.)"
inline constexpr double kContinuationDelay = 0.2;  // "the final step ... is reached after some delay"

// What the two nets share: the events, the decisions of the feedback exchange, the output.
struct DyadFloor {
  const scene::Scene* scene = nullptr;
  const DyadModel* model = nullptr;
  std::vector<GazeEvent> events;
  struct Feedback {
    bool decided = false, signalled = false;
    double signalTime = 0;
    bool answered = false;               // the listener's back-channel is over
    double answeredTime = 0;
  };
  std::map<size_t, Feedback> feedback;   // by event index of the pause
  std::map<std::string, std::vector<GazeShift>> gaze;
  std::map<std::string, std::vector<HeadMove>> head;
};

// The actions the nets share: a gaze shift (it holds until another changes it, §4.10) and
// a head nod (§4.10), recorded on the floor.
// `at`: the agent looked at for "other" and "up"; recorded in a group only (score.h).
void gazeAt(DyadFloor& floor, const std::string& agent, const std::string& target, double time,
            const std::string& node, const std::string& at = "");
void headNod(DyadFloor& floor, const std::string& agent, bool accent, double time);

class GazeNet : public patnet::Net {
 public:
  GazeNet(DyadFloor& floor, std::string agent);

 private:
  // Conditions (arcs out of the root and into the nodes).
  const GazeEvent& event() const { return floor_.events[index_]; }
  bool speaking() const { return event().speaker == agent_; }
  bool group() const { return floor_.scene->agents.size() > 2; }
  bool bystander() const { return !speaking() && event().listener != agent_ && group(); }
  // The agent this one faces in the turn: the speaker its addressee, a listener the speaker.
  std::string partner() const;
  // Whom the speaker looks at when yielding the floor: the next turn's speaker, else the addressee.
  std::string yieldsTo() const;
  std::vector<std::string> bystanders() const;
  bool yieldingNow() const;
  bool turnChanged() const;
  bool planningDue() const;
  bool commentDue() const;
  bool controlDue() const;
  bool feedbackDue() const;
  // Actions.
  void nextPhoneme();
  void turnChange();
  void declareDecision(const std::string& node, double p, const std::string& action);
  void gazeAt(const std::string& target, const std::string& at);
  void headNod(bool accent);
  void turnToPartner();
  void declareAccent(bool mayGlance);
  void glanceAtBystander();

  DyadFloor& floor_;
  std::string agent_;
  double accent_ = 0;                    // the turn's P(accent node acts)
  int accents_ = 0;                      // accents of the turn so far
  int glances_ = 0;                      // the speaker's glances so far: the next bystander in turn
  size_t index_ = 0;
  bool started_ = false;
  int turn_ = -1;
  bool planned_ = false, commented_ = false, controlled_ = false, fedBack_ = false;
  std::string decision_;                 // the node whose action is being performed
};

struct GazeResult {
  std::map<std::string, std::vector<GazeShift>> gaze;
  std::map<std::string, std::vector<HeadMove>> head;
  std::vector<patnet::Transition> trace;
};

// Runs both agents' gaze nets over the timeline on one scheduler seeded with the scene's
// seed ("gaze"). Each agent starts looking at the other; a gaze holds until changed.
GazeResult runGazeNets(const scene::Scene& scene, const speech::Timeline& t, const DyadModel& model);

}  // namespace animconv::behavior
