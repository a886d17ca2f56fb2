#pragma once
// What the conversation does that a director cuts on, read from speech.json and score.json:
// a listener's back-channel nod or brow raise (a reaction shot, He et al. '96), an emphatic
// accent and a long turn (a closer shot of the speaker). Each cue is a named rule.
#include <string>

#include "behavior/score.h"
#include "speech/timeline.h"

namespace animconv::direction {

// A turn at least this long is "long": the idioms move in closer during it.
inline constexpr double kLongTurnSeconds = 4.0;

class Cues {
 public:
  Cues(const speech::Timeline& timeline, const behavior::Score& score) : timeline_(timeline), score_(score) {}

  // A back-channel nod (§4.8's feedback, the head move's node "back-channel") or a brow raise
  // (AU1 or AU2) by `listener` starting in [t0, t1). Names what it found in `why`.
  bool listenerReacts(const std::string& listener, double t0, double t1, std::string* why = nullptr) const;

  // An emphatic accent of `speaker` in [t0, t1): a contrastive L+H* (theme focus, §4.1), or a
  // pitch accent the speaker marks twice, with a head nod (node "accent", §4.10) and a
  // gesture stroke (§4.4) on the same word.
  bool emphaticAccent(const std::string& speaker, double t0, double t1, std::string* why = nullptr) const;

  // Whether turn `turn` lasts kLongTurnSeconds or more.
  bool longTurn(int turn) const;

 private:
  const speech::Timeline& timeline_;
  const behavior::Score& score_;
};

}  // namespace animconv::direction
