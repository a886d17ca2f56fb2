#pragma once
// The conversation idiom as a PaT-Net (src/patnet/): He, Cohen and Salesin's idioms are
// finite-state machines whose states are shots and whose arcs fire on the conversation's
// events; here each state is a node whose action cuts to its shot and sleeps until the
// first cut point at which the shot has run its minimum length; the arcs, tried there in
// order, read the cues of what follows (cues.h). A node "<kind>/hold" keeps the shot to the
// next cut point. Choices the idiom leaves open (how to film a new turn) are probabilistic
// arcs drawn from the scene's seeded stream, so the same scene films the same way.
//
//   establishing --turn--> new-turn --p--> over-the-shoulder | closer
//   over-the-shoulder --long turn, emphatic accent--> closer
//   any --listener nods back or raises the brows--> reaction --> over-the-shoulder
//   any --wide due, or the last turn change a wide shot fits in--> establishing
#include <string>
#include <vector>

#include "direction/cues.h"
#include "direction/cut_points.h"
#include "patnet/net.h"
#include "scene/camera.h"

namespace animconv::direction {

// Back to the wide shot after this long without one (at a turn change).
inline constexpr double kWideEverySeconds = 12.0;

// A shot as the idiom decides it: where it starts, what it shows; framing comes after.
struct PlannedShot {
  int64_t first = 0;
  std::string kind, subject, speaker, addressee, reason;
};

struct IdiomInputs {
  const std::vector<CutPoint>* cuts = nullptr;
  const Cues* cues = nullptr;
  const scene::Camera* camera = nullptr;     // the viewer's preferences
  double fps = 30;
  int64_t frameCount = 0;
};

class ConversationIdiom : public patnet::Net {
 public:
  ConversationIdiom(IdiomInputs in, std::vector<PlannedShot>& out);

 private:
  // Actions.
  void cutTo(const std::string& kind);
  void holdToNextCut();
  // Conditions at the cut point the net has reached.
  bool over() { return over_; }
  bool turnChanges();
  bool listenerReacts();
  bool closerDue();
  bool wideDue();
  bool closing();
  bool inReaction() { return !out_.empty() && out_.back().kind == "reaction"; }
  bool allowed(const std::string& kind) const { return in_.camera->allows(kind); }
  // Helpers.
  const CutPoint& cut() const { return (*in_.cuts)[index_]; }
  int64_t minFrames(const std::string& kind) const;
  double nextCutTime() const;
  std::string substitute(const std::string& kind) const;
  void sleepToCut(size_t index);
  void declareCues(const std::string& from);

  IdiomInputs in_;
  std::vector<PlannedShot>& out_;
  size_t index_ = 0;           // the cut point the net stands at
  bool over_ = false;
  bool closed_ = false;        // the closing wide shot has begun
  double lastWide_ = 0;
};

// Runs the idiom over the conversation: the shots in order, the first at frame 0.
std::vector<PlannedShot> planShots(const IdiomInputs& in, uint64_t seed);

}  // namespace animconv::direction
