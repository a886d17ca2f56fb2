// Each dialogue act said as a turn (§2.1, §4.1): questions, answers, requests, proposals,
// acceptances and statements, from the act's logical content alone.
#include "core/error.h"
#include "language/turn_plan.h"

namespace animconv::language {

namespace {

PhrasePlan phrase(Tokens t, PhraseRole role) { return PhrasePlan{std::move(t), role}; }

// The atom a query is about: the first one said with a verb; the others describe its terms.
Atom mainAtom(const scene::World& w, const std::vector<Atom>& atoms) {
  for (const auto& a : atoms)
    if (!w.predicate(a[0]).isModifier()) return a;
  return atoms.at(0);
}

PhrasePlan particle(Grammar& g, Particle p) { return phrase(g.particle(p), PhraseRole::Particle); }

void sayAnswer(Grammar& g, const scene::World& w, const dialogue::Content& c, TurnPlan& plan) {
  const dialogue::Content& q = c.parts.at(0);
  if (!c.known) {
    plan.phrases.push_back(phrase(g.unknownAnswer(), PhraseRole::Final));
    return;
  }
  plan.phrases.push_back(particle(g, c.polarity ? Particle::Yes : Particle::No));
  std::vector<Atom> stated;
  for (const auto& a : q.atoms) stated.push_back(scene::substitute(a, c.binding));
  // Evidence that is not the asked proposition itself (the balance that proves "at least
  // fifty dollars") is what the answer says (§2.1: "the account contains eighty dollars").
  for (const auto& e : c.atoms)
    if (std::find(stated.begin(), stated.end(), e) == stated.end()) {
      plan.phrases.push_back(phrase(g.clause(e, Mood::Declarative), PhraseRole::Final));
      return;
    }
  if (c.polarity)
    plan.phrases.push_back(phrase(g.clause(mainAtom(w, stated), Mood::Declarative, stated, q.types), PhraseRole::Final));
  else
    plan.phrases.push_back(phrase(g.clause(mainAtom(w, q.atoms), Mood::Negative, q.atoms, q.types), PhraseRole::Final));
}

void sayProposal(Grammar& g, const dialogue::Turn& t, TurnPlan& plan) {
  const auto& steps = t.content.parts;
  for (size_t i = 0; i < steps.size(); ++i) {
    const dialogue::Content& s = steps[i];
    Tokens words = s.kind == "achieve" && s.agent == t.addressee ? g.verbPhrase(s, Mood::Imperative)
                   : s.kind == "can"                              ? g.verbPhrase(s.parts.at(0), Mood::Modal, "can")
                                                                  : g.verbPhrase(s, Mood::Modal, "will");
    if (i == 0) plan.mood = s.kind == "achieve" && s.agent == t.addressee ? "command" : "statement";
    bool last = i + 1 == steps.size();
    plan.phrases.push_back(phrase(words, last ? PhraseRole::Final : PhraseRole::Continuation));
    if (!last)
      plan.phrases.push_back(phrase(g.connective(Connective::AndThen), PhraseRole::Continuation));
  }
}

TurnPlan sayAct(Grammar& g, const dialogue::Turn& t) {
  TurnPlan plan;
  plan.mood = "statement";
  const dialogue::Content& c = t.content;
  const scene::World& w = g.world();
  if (t.act == "ask") {
    plan.mood = "question";
    plan.phrases.push_back(phrase(g.clause(mainAtom(w, c.atoms), Mood::Question, c.atoms, c.types), PhraseRole::Final));
  } else if (t.act == "answer") {
    sayAnswer(g, w, c, plan);
  } else if (t.act == "request") {
    plan.mood = "question";
    plan.phrases.push_back(phrase(g.request(c), PhraseRole::Final));
  } else if (t.act == "propose") {
    sayProposal(g, t, plan);
  } else if (t.act == "accept") {
    plan.phrases.push_back(particle(g, Particle::AllRight));
    for (size_t i = 0; i < c.parts.size(); ++i) {
      Tokens vp = g.verbPhrase(c.parts[i], i == 0 ? Mood::Lets : Mood::Bare);
      if (i > 0) append(plan.phrases.back().tokens, g.connective(Connective::And));
      if (i == 0) plan.phrases.push_back(phrase(vp, PhraseRole::Final));
      else plan.phrases.back().tokens.insert(plan.phrases.back().tokens.end(), vp.begin(), vp.end());
    }
  } else if (t.act == "inform" && c.kind == "can") {
    plan.phrases.push_back(phrase(g.verbPhrase(c.parts.at(0), Mood::Modal, "can"), PhraseRole::Final));
  } else if (t.act == "inform" && c.kind == "wait-for") {
    plan.phrases.push_back(phrase(g.verbPhrase(c, Mood::Modal, "will"), PhraseRole::Final));
  } else if (t.act == "inform" && c.kind == "cannot") {
    plan.phrases.push_back(phrase(g.verbPhrase(c.parts.at(0), Mood::Modal, "cannot"), PhraseRole::Final));
  } else {
    throw Error("turn " + std::to_string(t.index) + ": the grammar cannot say a '" + t.act + "' of '" + c.kind + "'");
  }
  return plan;
}

// A turn names its addressee when the hearers could not otherwise tell whom it is for: when the
// speaker turns to an agent who had no part in the previous turn, neither saying it nor being
// spoken to ("Alice, will you help me ..." after George spoke to Gilbert). A reply needs none, nor
// does the opening turn, nor any turn of a dyad, where both agents have a part in every turn.
bool callsTheAddressee(const dialogue::Turn& t, const dialogue::Turn* previous) {
  return previous && t.addressee != previous->speaker && t.addressee != previous->addressee;
}

}  // namespace

TurnPlan sayTurn(Grammar& g, const dialogue::Turn& t, const dialogue::Turn* previous) {
  TurnPlan plan = sayAct(g, t);
  if (callsTheAddressee(t, previous)) plan.phrases.insert(plan.phrases.begin(), phrase({g.vocative()}, PhraseRole::Vocative));
  return plan;
}

}  // namespace animconv::language
