#include "language/languages.h"

#include "language/en/english_grammar.h"
#include "language/it/italian_grammar.h"

namespace animconv::language {

namespace {

template <typename G>
std::unique_ptr<Grammar> make(const scene::Scene& s, DiscourseModel& m, std::string speaker, std::string addressee) {
  return std::make_unique<G>(s, m, std::move(speaker), std::move(addressee));
}

// English forms are each entry's own fields, checked as the scene is read (scene/world_parse.cpp).
void englishLexicon(const scene::Scene&) {}

}  // namespace

const std::vector<Language>& languages() {
  static const std::vector<Language> kLanguages = {
      {"en", "English", "english", make<en::EnglishGrammar>, englishLexicon, {}},
      {"it", "Italian", "italian", make<it::ItalianGrammar>, it::checkLexicon, {"L*"}},
  };
  return kLanguages;
}

const Language& languageOf(const scene::Scene& scene) {
  std::string known;
  for (const auto& l : languages()) {
    if (l.code == scene.language) return l;
    known += (known.empty() ? "" : ", ") + l.code;
  }
  scene.fail("/language", "unknown language '" + scene.language + "'; expected one of: " + known);
}

void checkLanguage(const scene::Scene& scene) { languageOf(scene).checkLexicon(scene); }

}  // namespace animconv::language
