#include "dialogue/beliefs.h"

#include <algorithm>
#include <cstdlib>

namespace animconv::dialogue {

using scene::isNumber;
using scene::isVariable;

bool isGround(const Atom& a) {
  return std::none_of(a.begin() + 1, a.end(), [](const std::string& s) { return isVariable(s); });
}

bool match(const Atom& pattern, const Atom& ground, Binding& b) {
  if (pattern.size() != ground.size() || pattern[0] != ground[0]) return false;
  Binding trial = b;
  for (size_t i = 1; i < pattern.size(); ++i) {
    const std::string& p = pattern[i];
    if (isVariable(ground[i])) continue;  // an open position of a goal matches anything
    if (isVariable(p)) {
      auto [it, inserted] = trial.emplace(p, ground[i]);
      if (!inserted && it->second != ground[i]) return false;
    } else if (p != ground[i]) {
      return false;
    }
  }
  b = std::move(trial);
  return true;
}

Beliefs::Beliefs(const scene::World& world, std::vector<std::string> agents)
    : world_(&world), agents_(std::move(agents)) {}

void Beliefs::believe(const Atom& a) {
  if (std::find(atoms_.begin(), atoms_.end(), a) == atoms_.end()) atoms_.push_back(a);
}

void Beliefs::refute(const Query& q) {
  if (!refuted(q)) refuted_.push_back(q);
}

bool Beliefs::refuted(const Query& q) const {
  return std::find(refuted_.begin(), refuted_.end(), q) != refuted_.end();
}

bool Beliefs::fitsType(const std::string& value, const std::string& type) const {
  if (type.empty() || type == "thing") return true;
  if (type == "agent") return std::find(agents_.begin(), agents_.end(), value) != agents_.end();
  if (isNumber(value)) return type == "number" || world_->lexicon.count(type) > 0;  // an amount of a unit
  const scene::Entity* e = world_->findEntity(value);
  return e && e->conceptName == type;
}

// A comparison predicate is true when the base predicate's number reaches the bound
// ("the account contains eighty dollars" proves "at least fifty"), false when it falls short.
Proof Beliefs::prove(const Atom& ground) const {
  Proof p;
  const scene::Predicate& pred = world_->predicate(ground[0]);
  if (pred.isComparison()) {
    Atom base = ground;
    base[0] = pred.atLeast;
    size_t numeric = ground.size() - 1;
    for (const Atom& a : atoms_) {
      if (a.size() != base.size() || a[0] != base[0]) continue;
      if (!std::equal(a.begin() + 1, a.begin() + numeric, base.begin() + 1)) continue;
      double have = std::strtod(a[numeric].c_str(), nullptr);
      double need = std::strtod(ground[numeric].c_str(), nullptr);
      p.truth = have >= need ? Truth::True : Truth::False;
      p.evidence = {a};
      return p;
    }
  }
  if (std::find(atoms_.begin(), atoms_.end(), ground) != atoms_.end()) {
    p.truth = Truth::True;
    p.evidence = {ground};
  } else if (refuted(Query{{ground}, {}})) {
    p.truth = Truth::False;
  }
  return p;
}

void Beliefs::solveFrom(const Query& q, size_t i, Binding& b, std::vector<Atom>& evidence,
                        std::vector<Proof>& out, size_t limit) const {
  if (out.size() >= limit) return;
  if (i == q.atoms.size()) {
    out.push_back(Proof{Truth::True, b, evidence});
    return;
  }
  Atom a = substitute(q.atoms[i], b);
  if (isGround(a)) {
    Proof p = prove(a);
    if (p.truth != Truth::True) return;
    size_t mark = evidence.size();
    evidence.insert(evidence.end(), p.evidence.begin(), p.evidence.end());
    solveFrom(q, i + 1, b, evidence, out, limit);
    evidence.resize(mark);
    return;
  }
  for (const Atom& fact : atoms_) {
    Binding next = b;
    if (!match(a, fact, next)) continue;
    bool typed = true;
    for (const auto& [var, value] : next)
      if (!b.count(var) && q.types.count(var) && !fitsType(value, q.types.at(var))) typed = false;
    if (!typed) continue;
    evidence.push_back(fact);
    solveFrom(q, i + 1, next, evidence, out, limit);
    evidence.pop_back();
  }
}

std::vector<Proof> Beliefs::solve(const Query& q, size_t limit) const {
  std::vector<Proof> out;
  Binding b;
  std::vector<Atom> evidence;
  solveFrom(q, 0, b, evidence, out, limit);
  return out;
}

Proof Beliefs::ask(const Query& q) const {
  auto solutions = solve(q, 1);
  if (!solutions.empty()) return solutions.front();
  Proof p;
  if (refuted(q)) {
    p.truth = Truth::False;
    return p;
  }
  // A ground comparison that falls short is false, with the number that refutes it.
  if (q.atoms.size() == 1 && isGround(q.atoms[0])) {
    Proof single = prove(q.atoms[0]);
    if (single.truth == Truth::False) return single;
  }
  return p;
}

}  // namespace animconv::dialogue
