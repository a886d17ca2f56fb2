#pragma once
// What an agent learns from what it hears and sees (§2.1): every act updates every hearer's
// beliefs, the overhearers' too; an action performed brings about its effects.
#include <vector>

#include "dialogue/mind.h"

namespace animconv::dialogue {

void hear(Mind& m, const scene::World& w, const Turn& t);

// The ground effects of a performed action.
std::vector<Atom> effectsOf(const scene::World& w, const Event& perform);

}  // namespace animconv::dialogue
