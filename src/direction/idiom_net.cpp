#include "direction/idiom_net.h"

#include <cmath>

#include <fmt/core.h>

#include "core/time.h"
#include "patnet/scheduler.h"

namespace animconv::direction {

ConversationIdiom::ConversationIdiom(IdiomInputs in, std::vector<PlannedShot>& out)
    : Net("conversation-idiom"), in_(in), out_(out) {
  for (const std::string& kind : scene::kShotKinds) {
    node(kind, [this, kind] { cutTo(kind); });
    node(kind + "/hold", &ConversationIdiom::holdToNextCut);
  }
  node("new-turn");
  node("end");
  setInitial("establishing");
  for (const std::string& kind : scene::kShotKinds) {
    declareCues(kind);
    declareCues(kind + "/hold");
    always(kind, kind + "/hold", "nothing to cut on");
    always(kind + "/hold", kind + "/hold", "nothing to cut on");
  }
  // A new speaker: over the listener's shoulder, or closer on a long or emphatic turn; which
  // one is the idiom's free choice.
  arc("new-turn", "establishing", &ConversationIdiom::wideDue, "no wide shot for a while");
  arc("new-turn", "closer", &ConversationIdiom::closerDue, "the new turn is long or emphatic");
  probable("new-turn", "over-the-shoulder", 3, "over the listener's shoulder");
  probable("new-turn", "closer", 1, "closer on the speaker");
}

void ConversationIdiom::declareCues(const std::string& from) {
  arc(from, "end", &ConversationIdiom::over, "the clip is over");
  arc(from, "establishing", &ConversationIdiom::closing, "back to the wide shot to close");
  arc(from, "reaction", &ConversationIdiom::listenerReacts, "the listener reacts");
  arc(from, "new-turn", &ConversationIdiom::turnChanges, "the turn changes");
  arc(from, "over-the-shoulder", &ConversationIdiom::inReaction, "back to the speaker");
  arc(from, "closer", &ConversationIdiom::closerDue, "a long turn or an emphatic accent");
}

int64_t ConversationIdiom::minFrames(const std::string& kind) const {
  const double s = kind == "reaction" ? in_.camera->minReactionSeconds : in_.camera->minShotSeconds;
  return static_cast<int64_t>(std::ceil(s * in_.fps - 1e-9));
}

double ConversationIdiom::nextCutTime() const {
  return index_ + 1 < in_.cuts->size() ? (*in_.cuts)[index_ + 1].time : frameTime(in_.frameCount, in_.fps);
}

// The kind to film when `kind` is not among the viewer's: the nearest allowed one.
std::string ConversationIdiom::substitute(const std::string& kind) const {
  static const std::vector<std::string> wide = {"establishing", "over-the-shoulder", "closer", "reaction"};
  static const std::vector<std::string> near = {"over-the-shoulder", "closer", "establishing", "reaction"};
  static const std::vector<std::string> close = {"closer", "over-the-shoulder", "establishing", "reaction"};
  const auto& order = kind == "establishing" ? wide : kind == "closer" ? close : near;
  if (allowed(kind)) return kind;
  for (const auto& k : order)
    if (allowed(k)) return k;
  return kind;
}

void ConversationIdiom::sleepToCut(size_t index) {
  if (index >= in_.cuts->size()) {
    over_ = true;
    index_ = in_.cuts->size() - 1;
    sleepUntil(frameTime(in_.frameCount, in_.fps));
    return;
  }
  index_ = index;
  sleepUntil(cut().time);
}

void ConversationIdiom::cutTo(const std::string& wanted) {
  const std::string kind = substitute(wanted);
  const CutPoint& c = cut();
  const bool reaction = kind == "reaction";
  PlannedShot s;
  s.first = c.frame;
  s.kind = kind;
  s.speaker = c.speaker;
  s.addressee = c.addressee;
  s.subject = kind == "establishing" ? "" : reaction ? c.addressee : c.speaker;
  s.reason = currentNode();
  if (c.turn >= 0) s.reason = fmt::format("turn {}, {} to {}", c.turn, c.speaker, c.addressee);
  const bool same = !out_.empty() && out_.back().kind == s.kind && out_.back().subject == s.subject;
  // A shot that could not run its minimum before the clip ends is not cut to.
  const bool fits = in_.frameCount - c.frame >= minFrames(kind);
  if (!out_.empty() && (same || !fits)) return holdToNextCut();
  if (kind == "establishing") lastWide_ = c.time;
  out_.push_back(std::move(s));
  // Asleep until the first cut point at which this shot has lasted its minimum.
  size_t next = index_ + 1;
  while (next < in_.cuts->size() && (*in_.cuts)[next].frame - c.frame < minFrames(kind)) ++next;
  sleepToCut(next);
}

void ConversationIdiom::holdToNextCut() {
  // A hold keeps the shot to the next cut point, which the shot has already run long enough for.
  sleepToCut(index_ + 1);
}

bool ConversationIdiom::turnChanges() {
  return cut().turnBoundary && !out_.empty() && out_.back().speaker != cut().speaker;
}

bool ConversationIdiom::listenerReacts() {
  // Within a turn: at a turn change the new speaker comes first.
  if (!allowed("reaction") || inReaction() || cut().turnBoundary) return false;
  const double t0 = cut().time;
  const double t1 = std::max(nextCutTime(), t0 + in_.camera->minReactionSeconds);
  return in_.cues->listenerReacts(cut().addressee, t0, t1);
}

bool ConversationIdiom::closerDue() {
  if (!allowed("closer")) return false;
  if (!out_.empty() && out_.back().kind == "closer" && out_.back().subject == cut().speaker) return false;
  const double t0 = cut().time, t1 = std::max(nextCutTime(), t0 + in_.camera->minShotSeconds);
  return (in_.cues->longTurn(cut().turn) && !cut().turnBoundary) || in_.cues->emphaticAccent(cut().speaker, t0, t1);
}

bool ConversationIdiom::wideDue() {
  return allowed("establishing") && cut().time - lastWide_ >= kWideEverySeconds;
}

// The last turn change after which a wide shot still runs its minimum: the idiom ends wide.
bool ConversationIdiom::closing() {
  if (closed_) return true;  // once wide to close, wide to the end
  if (!allowed("establishing") || !cut().turnBoundary) return false;
  const int64_t need = minFrames("establishing");
  if (in_.frameCount - cut().frame < need) return false;
  for (size_t i = index_ + 1; i < in_.cuts->size(); ++i)
    if ((*in_.cuts)[i].turnBoundary && in_.frameCount - (*in_.cuts)[i].frame >= need) return false;
  closed_ = true;
  return true;
}

std::vector<PlannedShot> planShots(const IdiomInputs& in, uint64_t seed) {
  std::vector<PlannedShot> shots;
  patnet::Scheduler scheduler(Rng(seed, in.camera->stream));
  scheduler.invoke<ConversationIdiom>(in, shots);
  scheduler.run();
  return shots;
}

}  // namespace animconv::direction
