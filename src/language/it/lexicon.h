#pragma once
// The Italian words of the world's concepts: each lexicon entry's "it" section (docs/dialogue.md,
// "Adding a language"), checked here, and the words of the grammar's own concepts.
#include <string>

#include "scene/scene.h"

namespace animconv::language::it {

// The six persons of a verb paradigm, in the order the lexicon lists them.
enum Person { First = 0, Second = 1, Third = 2, FirstPlural = 3, SecondPlural = 4, ThirdPlural = 5 };

// The concept's Italian words: its "it" section, or for the grammar's own concepts (help,
// get, wait-for) when the world gives none, aiutare, ottenere, aspettare. Throws Error when
// the concept has no Italian words (checkLexicon finds that first, located).
const scene::LexicalForms& italianForms(const scene::World& world, const std::string& conceptName);

// Every concept of the scene's lexicon has the Italian forms its English ones call for: a noun
// its noun, plural and gender, a verb its infinitive and six present forms, an adjective its
// form and position. Located errors at the entry or its "it" section.
void checkLexicon(const scene::Scene& scene);

}  // namespace animconv::language::it
