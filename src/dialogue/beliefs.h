#pragma once
// One agent's beliefs about the world (§4.1): the atoms it holds true, the questions it knows
// have no answer, and proofs of queries against them. Comparison predicates
// (contains-at-least) are proved from their base predicate's numbers.
#include <map>
#include <string>
#include <vector>

#include "scene/world.h"

namespace animconv::dialogue {

using scene::Atom;
using scene::Binding;
using scene::substitute;

enum class Truth { True, False, Unknown };

// A conjunction of atoms whose ?variables have types ("?check": "check").
struct Query {
  std::vector<Atom> atoms;
  std::map<std::string, std::string> types;
  bool operator==(const Query& o) const { return atoms == o.atoms; }
};

struct Proof {
  Truth truth = Truth::Unknown;
  Binding binding;             // values of the query's variables when true
  std::vector<Atom> evidence;  // the ground atoms that prove (or refute) it
};

bool isGround(const Atom& a);
// Extends b so that pattern (with ?variables) equals ground; false when they cannot match.
bool match(const Atom& pattern, const Atom& ground, Binding& b);

class Beliefs {
 public:
  Beliefs(const scene::World& world, std::vector<std::string> agents);

  void believe(const Atom& a);
  void refute(const Query& q);
  bool refuted(const Query& q) const;

  Proof prove(const Atom& ground) const;             // a single ground atom
  std::vector<Proof> solve(const Query& q, size_t limit = 16) const;  // the ways it is true
  Proof ask(const Query& q) const;                   // true, false (refuted) or unknown

  const std::vector<Atom>& atoms() const { return atoms_; }

 private:
  bool fitsType(const std::string& value, const std::string& type) const;
  void solveFrom(const Query& q, size_t i, Binding& b, std::vector<Atom>& evidence,
                 std::vector<Proof>& out, size_t limit) const;

  const scene::World* world_;
  std::vector<std::string> agents_;
  std::vector<Atom> atoms_;
  std::vector<Query> refuted_;
};

}  // namespace animconv::dialogue
