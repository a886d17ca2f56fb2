// Emblems (§4.6, §4.9) on the speech: an agent's emblems as the scene gives them
// (scene/emblem.h), at their time or on every matching word the agent speaks.
#include <algorithm>
#include <cctype>

#include "behavior/face_signals.h"

namespace animconv::behavior {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

FacialAction emblemSpan(const std::string& au, double start, double end, double amount, std::string reason) {
  return facialSpan(au, "emblem", start, end, 0.1, 0.25, 0.75, amount, std::move(reason));
}

}  // namespace

void checkEmblems(const scene::Agent& agent) {
  std::string list;
  for (const auto& au : kActionUnits) list += (list.empty() ? "" : ", ") + au;
  for (const auto& e : agent.emblems)
    if (std::find(kActionUnits.begin(), kActionUnits.end(), e.au) == kActionUnits.end())
      e.auPlace.fail("expected one of the face's action units " + list + ", found '" + e.au + "'");
}

std::vector<FacialAction> emblems(const scene::Scene&, const speech::Timeline& t, const scene::Agent& agent) {
  checkEmblems(agent);
  std::vector<FacialAction> out;
  for (const auto& e : agent.emblems) {
    if (e.at) {
      const double start = *e.at;
      out.push_back(emblemSpan(e.au, start, start + e.duration.value_or(1.0), e.amount,
                               e.meaning + " at " + std::to_string(start) + " s"));
      continue;
    }
    const std::string word = lower(*e.word);
    size_t found = 0;
    for (const auto& turn : t.turns) {
      if (turn.speaker != agent.name || (e.turn && turn.index != *e.turn)) continue;
      for (const auto& phrase : turn.phrases)
        for (const auto& w : phrase.words)
          if (lower(w.text) == word) {
            out.push_back(emblemSpan(e.au, w.start, e.duration ? w.start + *e.duration : w.end, e.amount,
                                     e.meaning + " on '" + w.text + "' (turn " + std::to_string(turn.index) + ")"));
            ++found;
          }
    }
    if (!found) e.wordPlace.fail("no word '" + word + "' spoken by " + agent.name + (e.turn ? " in that turn" : ""));
  }
  return out;
}

}  // namespace animconv::behavior
