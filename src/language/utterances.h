#pragma once
// Data contract say -> speak (utterances.json): each turn's words with their information
// structure and intonation (§4.1, after Steedman [36], Prevost & Steedman [31], Prince [32]).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_optional.h"

namespace animconv {
using Json = nlohmann::json;
}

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

void to_json(Json& j, const Word& w);
void from_json(const Json& j, Word& w);
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(IntonationalPhrase, words, boundary, nucleus, pauseAfter)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Utterance, index, speaker, addressee, act, mood, text, phrases)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Utterances, scene, turns)

void writeUtterances(const std::filesystem::path& path, const Utterances& u);
Utterances readUtterances(const std::filesystem::path& path);  // error names 'animconv say'

}  // namespace animconv::language
