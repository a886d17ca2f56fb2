#pragma once
// Emblems (§4.6, §4.9): facial expressions "performed consciously" that "must be specified by
// the user". An agent's "emblems" list in the scene gives each one at a word or at a time:
//   {"au": "AU12", "word": "fifty", "turn": 4, "amount": 0.6, "duration": 0.8, "meaning": "smile"}
//   {"au": "AU15", "at": 3.2, "duration": 1.0}
// Parsed here, with the scene; behave places them on the speech (behavior/face_emblems.cpp)
// and checks the action unit against the face's, each through the place it was read from.
#include <optional>
#include <string>
#include <vector>

#include "core/json_document.h"

namespace animconv::scene {

struct Emblem {
  std::string au;                      // a FACS action unit, "AU12"
  std::optional<std::string> word;     // matches the agent's own words, case-insensitive...
  std::optional<int> turn;             // ... in every turn, or in this one only
  std::optional<double> at;            // or a time on the speech clock, seconds
  std::optional<double> duration;      // default: the word's span, or 1 s after `at`
  double amount = 1;                   // 0..1
  std::string meaning = "emblem";
  JsonPlace auPlace, wordPlace;        // for the errors behave finds
};

// Throws a located Error for a malformed entry (exactly one of "word" and "at").
std::vector<Emblem> parseEmblems(const JsonNode& list);

}  // namespace animconv::scene
