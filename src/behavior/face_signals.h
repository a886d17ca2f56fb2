#pragma once
// The facial expression generator (§4.9): FACS action units, each with its time of
// occurrence and its type, clustered into the paper's functional groups. Lip shapes are
// the fifth group (lips.h). Every rule draws from its own seeded stream, so a change in
// one group never shifts the draws of another.
#include <string>
#include <vector>

#include "behavior/face_vocabulary.h"
#include "behavior/score.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::behavior {

// Conversational signals (§4.9, §2.4): a brow raise (AU1+AU2) that starts and ends with
// each accented word, with probability browRaiseOnAccent; and a brow raise on the last word
// of every question, marking its end (§2.1).
std::vector<FacialAction> conversationalSignals(const speech::Timeline& t, const scene::Agent& agent,
                                                uint64_t seed);

// Punctuators (§4.9, §2.4): on the pause after each of the agent's intonational phrases.
// After a statement or a question (L-L%, H-H%, or the turn's last phrase) a blink (AU45)
// synchronized with the pause's first phoneme; after a continuation (L-H%) inside a turn a
// frown (AU4) with probability frownOnPause.
std::vector<FacialAction> punctuators(const speech::Timeline& t, const scene::Agent& agent, uint64_t seed);

// Manipulators (§4.6): blinks to wet the eyes, blinkRate per minute over the whole
// conversation, skipped where a punctuator blink has just wetted them.
std::vector<FacialAction> manipulators(const speech::Timeline& t, const scene::Agent& agent,
                                       const std::vector<FacialAction>& punctuatorBlinks, uint64_t seed);

// Emblems (§4.6): given by hand in the scene, the agent's "emblems" list (face_emblems.cpp).
// A word no one speaks, or an action unit the face lacks, is an error at the emblem's place.
std::vector<FacialAction> emblems(const scene::Scene& scene, const speech::Timeline& t, const scene::Agent& agent);
// The emblems' action units against the face's (kActionUnits), for `animconv check`.
void checkEmblems(const scene::Agent& agent);

// All groups for one agent, in time order.
std::vector<FacialAction> facialExpression(const scene::Scene& scene, const speech::Timeline& t,
                                           const scene::Agent& agent);

// A blink fitted into [start, end): closing, closed, opening (§2.4: "some are more adapted
// to the phoneme level, like an eye blink").
FacialAction blinkAt(double start, double end, std::string group, std::string reason);
// An action unit held from start to end (at least minSeconds), reaching its peak and starting
// to relax at the given shares of its span.
FacialAction facialSpan(const std::string& au, std::string group, double start, double end, double minSeconds,
                        double attackShare, double relaxShare, double amount, std::string reason);

}  // namespace animconv::behavior
