#pragma once
// Data contract say -> speak (utterances.json): each turn's words with their information
// structure and intonation (§4.1, after Steedman [36], Prevost & Steedman [31], Prince [32]).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_fields.h"

namespace animconv::language {

struct Word {
  std::string text;                      // as spoken, with its capital if sentence-initial
  std::string lemma;                     // "have"
  std::optional<std::string> conceptName;  // JSON "concept": the lexicon concept it realizes
  std::optional<std::string> referent;   // the world entity it refers to: "check1"
  std::optional<std::string> accent;     // ToBI pitch accent: "H*", "L+H*", ... or none
  std::string info = "rheme";            // "theme" or "rheme"
  bool focus = false;                    // marked by the information structure
  std::optional<std::string> status;     // "hearer-new", "discourse-new-hearer-old", "old"
  std::string semanticClass = "none";    // "concrete", "abstract", "spatializeable", "none"
  std::string punctuation;               // what follows the word in the text: "?", ",", ""
};

struct IntonationalPhrase {
  std::vector<Word> words;
  std::string boundary = "L-L%";         // phrase accent + boundary tone: L-L%, H-H%, L-H%
  int nucleus = -1;                      // index in words of the nuclear stress (last accent)
  double pauseAfter = 0;                 // seconds of silence after the phrase, within the turn
};

struct Utterance {
  int index = 0;
  std::string speaker;
  std::string addressee;
  std::string act;                       // "ask", "answer", "propose", "accept", "inform", ...
  std::string mood;                      // "question" (yes/no), "statement", "command"
  std::string text;                      // the whole turn as a plain string
  std::vector<IntonationalPhrase> phrases;
};

struct Utterances {
  std::string scene;
  std::vector<Utterance> turns;
};

constexpr auto jsonFields(const Word*) {
  return std::tuple{jsonField("text", &Word::text), jsonField("lemma", &Word::lemma),
                    jsonField("concept", &Word::conceptName), jsonField("referent", &Word::referent),
                    jsonField("accent", &Word::accent), jsonField("info", &Word::info),
                    jsonField("focus", &Word::focus), jsonField("status", &Word::status),
                    jsonField("semanticClass", &Word::semanticClass), jsonField("punctuation", &Word::punctuation)};
}
constexpr auto jsonFields(const IntonationalPhrase*) {
  return std::tuple{jsonField("words", &IntonationalPhrase::words), jsonField("boundary", &IntonationalPhrase::boundary),
                    jsonField("nucleus", &IntonationalPhrase::nucleus),
                    jsonField("pauseAfter", &IntonationalPhrase::pauseAfter)};
}
constexpr auto jsonFields(const Utterance*) {
  return std::tuple{jsonField("index", &Utterance::index), jsonField("speaker", &Utterance::speaker),
                    jsonField("addressee", &Utterance::addressee), jsonField("act", &Utterance::act),
                    jsonField("mood", &Utterance::mood), jsonField("text", &Utterance::text),
                    jsonField("phrases", &Utterance::phrases)};
}
constexpr auto jsonFields(const Utterances*) {
  return std::tuple{jsonField("scene", &Utterances::scene), jsonField("turns", &Utterances::turns)};
}

void writeUtterances(const std::filesystem::path& path, const Utterances& u);
Utterances readUtterances(const std::filesystem::path& path);  // error names 'animconv say'

}  // namespace animconv::language
