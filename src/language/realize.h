#pragma once
// `animconv say`: the planned dialogue realized as words with information structure and
// intonation (§4.1, §4.2): the utterances.json contract (utterances.h).
#include "dialogue/dialogue.h"
#include "language/utterances.h"
#include "scene/scene.h"

namespace animconv::language {

Utterances realize(const scene::Scene& scene, const dialogue::Dialogue& dialogue);

// "Gilbert: Do you have a blank check?" one line per turn, for people and tests.
std::string transcript(const Utterances& u);

}  // namespace animconv::language
