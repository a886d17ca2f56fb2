#include "direction/cues.h"

#include <fmt/core.h>

namespace animconv::direction {

namespace {

const behavior::AgentScore* agentScore(const behavior::Score& score, const std::string& name) {
  for (const auto& a : score.agents)
    if (a.agent == name) return &a;
  return nullptr;
}

bool isBrowRaise(const std::string& au) { return au == "AU1" || au == "AU2"; }

}  // namespace

bool Cues::listenerReacts(const std::string& listener, double t0, double t1, std::string* why) const {
  const behavior::AgentScore* a = agentScore(score_, listener);
  if (!a) return false;
  for (const auto& h : a->head)
    if (h.node == "back-channel" && h.start >= t0 && h.start < t1) {
      if (why) *why = fmt::format("{} nods back at {:.2f} s", listener, h.start);
      return true;
    }
  for (const auto& f : a->face)
    if (isBrowRaise(f.au) && f.start >= t0 && f.start < t1) {
      // The listener's own accents raise the brows too; only a raise while another speaks reacts.
      bool speaking = false;
      for (const auto& turn : timeline_.turns)
        if (turn.speaker == listener && f.start >= turn.start && f.start < turn.end) speaking = true;
      if (speaking) continue;
      if (why) *why = fmt::format("{} raises the brows at {:.2f} s", listener, f.start);
      return true;
    }
  return false;
}

bool Cues::emphaticAccent(const std::string& speaker, double t0, double t1, std::string* why) const {
  const behavior::AgentScore* a = agentScore(score_, speaker);
  for (const auto& turn : timeline_.turns) {
    if (turn.speaker != speaker || turn.end <= t0 || turn.start >= t1) continue;
    for (const auto& phrase : turn.phrases)
      for (const auto& w : phrase.words) {
        if (!w.accent || w.start < t0 || w.start >= t1) continue;
        if (*w.accent == "L+H*") {
          if (why) *why = fmt::format("contrastive L+H* on '{}'", w.text);
          return true;
        }
        if (!a) continue;
        bool nod = false, stroke = false;
        for (const auto& h : a->head) nod = nod || (h.node == "accent" && h.start >= w.start - 0.05 && h.start < w.end);
        for (const auto& g : a->gestures)
          stroke = stroke || (!g.aborted && g.phases.stroke >= w.start - 0.1 && g.phases.stroke <= w.end + 0.1);
        if (nod && stroke) {
          if (why) *why = fmt::format("{} on '{}' with a nod and a stroke", *w.accent, w.text);
          return true;
        }
      }
  }
  return false;
}

bool Cues::longTurn(int turn) const {
  for (const auto& t : timeline_.turns)
    if (t.index == turn) return t.end - t.start >= kLongTurnSeconds;
  return false;
}

}  // namespace animconv::direction
