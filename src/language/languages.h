#pragma once
// The languages the realizer speaks, each a folder of its own (src/language/<code>/) with its
// Grammar and the checks of its lexicon forms. Adding one means adding its folder and a line
// in languages.cpp; nothing in the other languages changes (docs/dialogue.md, "Adding a language").
#include <memory>
#include <string>
#include <vector>

#include "language/grammar.h"
#include "language/turn_plan.h"

namespace animconv::language {

struct Language {
  std::string code;           // the scene's `language`: "en"
  std::string name;           // "English", for messages
  std::string festivalName;   // the language Festival's voice descriptions give: "english"
  std::unique_ptr<Grammar> (*grammar)(const scene::Scene&, DiscourseModel&, std::string speaker, std::string addressee);
  void (*checkLexicon)(const scene::Scene&);  // located errors for words the grammar will need
  Prosody prosody;            // where its tune departs from intonation.cpp's rules
};

const std::vector<Language>& languages();
// The scene's language; an unknown code is a located error at /language.
const Language& languageOf(const scene::Scene& scene);
// languageOf, and the lexicon has the words that language's grammar will ask for.
void checkLanguage(const scene::Scene& scene);

}  // namespace animconv::language
