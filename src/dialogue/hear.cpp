#include "dialogue/hear.h"

#include <algorithm>

#include "core/error.h"

namespace animconv::dialogue {

namespace {

// "I can withdraw fifty dollars for you" says that the step's preconditions hold, but for
// those the steps before it in the same plan bring about.
void learnWhatCanMeans(Mind& m, const scene::World& w, const Content& can, const std::vector<Atom>& broughtAbout) {
  const Content& step = can.parts.at(0);
  for (const auto& a : w.actions) {
    if (a.name != step.action) continue;
    for (const auto& pre : a.preconditions) {
      Atom g = substitute(pre, step.arguments);
      if (isGround(g) && std::find(broughtAbout.begin(), broughtAbout.end(), g) == broughtAbout.end()) m.learn(g);
    }
  }
}

}  // namespace

std::vector<Atom> effectsOf(const scene::World& w, const Event& e) {
  for (const auto& a : w.actions) {
    if (a.name != e.action) continue;
    std::vector<Atom> out;
    for (const auto& eff : a.effects) out.push_back(substitute(eff, e.arguments));
    return out;
  }
  throw Error("unknown action '" + e.action + "'");
}

void hear(Mind& m, const scene::World& w, const Turn& t) {
  m.heard.push_back(t);
  const Content& c = t.content;
  if (t.act == "inform" && c.kind == "can") learnWhatCanMeans(m, w, c, {});
  if (t.act == "propose") {
    std::vector<Atom> broughtAbout;
    for (const Content& part : c.parts) {
      if (part.kind == "achieve") broughtAbout.push_back(part.atoms.at(0));
      if (part.kind == "can") {
        learnWhatCanMeans(m, w, part, broughtAbout);
        // A step of the speaker's own brings about what the steps after it need.
        const Content& step = part.parts.at(0);
        Event done{-1, "perform", step.agent, {}, step.action, step.arguments, ""};
        for (const Atom& a : effectsOf(w, done)) broughtAbout.push_back(a);
      }
    }
  }
  if (t.act == "answer" && c.known) {
    Query q{c.parts.at(0).atoms, c.parts.at(0).types};
    if (c.polarity) {
      for (const Atom& a : q.atoms) m.learn(substitute(a, c.binding));
      for (const Atom& a : c.atoms) m.learn(a);
    } else if (!c.atoms.empty()) {
      for (const Atom& a : c.atoms) m.learn(a);
    } else {
      m.refute(q);
    }
  }
  // An acceptance right after a proposal between the same two agents makes that plan theirs;
  // the others heard it but are not party to it.
  if (t.act == "accept" && m.heard.size() >= 2 && (m.self == t.speaker || m.self == t.addressee)) {
    const Turn& before = m.heard[m.heard.size() - 2];
    if (before.act == "propose" && before.speaker == t.addressee && before.addressee == t.speaker)
      m.agreed[m.self == t.speaker ? t.addressee : t.speaker] = before.content.parts;
  }
}

}  // namespace animconv::dialogue
