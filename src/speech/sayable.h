#pragma once
// What Festival can be asked to say: checked for every turn before anything is synthesized,
// so a bad turn is one clear error naming it and nothing is written.
#include <string>

#include "core/json_document.h"
#include "language/utterances.h"

namespace animconv::speech {

// "turn 3 (George)": how errors name a turn.
std::string turnName(const language::Utterance& turn);

// Throws InputError naming the turn (and word) when a turn is empty, a phrase has no words,
// a word has characters Festival cannot say, or a ToBI label is unknown; at the word's place
// in `source`, the utterances.json it was read from, when given.
void checkSayable(const language::Utterances& utterances, const JsonDocument* source = nullptr);

}  // namespace animconv::speech
