#include "behavior/head_nod.h"

#include <algorithm>

namespace animconv::behavior {

namespace {

struct NodShape {
  double angleDegrees, angularVelocity;  // per cycle: down by the angle and back up
  int cycles;
  const char* node;
};

// The speaker punctuates an accent with one larger nod; the listener's back-channel is two
// small, slower ones (§4.10).
constexpr NodShape kAccentNod{10, 80, 1, "accent"};
constexpr NodShape kBackChannelNod{5, 40, 2, "back-channel"};

}  // namespace

HeadMove nod(NodFunction function, double start, double nodAmplitude) {
  const NodShape& s = function == NodFunction::Accent ? kAccentNod : kBackChannelNod;
  HeadMove m;
  m.lexeme = "NOD";
  m.cycles = s.cycles;
  m.angleDegrees = s.angleDegrees * nodAmplitude;
  // A larger nod is also a little faster, so it does not drag on; never slower than nominal.
  m.angularVelocity = s.angularVelocity * std::max(1.0, nodAmplitude);
  m.start = start;
  m.end = start + s.cycles * (m.angleDegrees > 0 ? 2 * m.angleDegrees / m.angularVelocity : 0.1);
  m.node = s.node;
  return m;
}

}  // namespace animconv::behavior
