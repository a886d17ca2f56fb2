#pragma once
// Data contract say -> speak (utterances.json): each turn's words with their information
// structure and intonation (§4.1, after Steedman [36], Prevost & Steedman [31], Prince [32]).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_document.h"
#include "core/json_fields.h"
#include "dialogue/dialogue.h"
#include "scene/scene.h"

namespace animconv::language {

// The contract's vocabularies: ToBI pitch accents and phrase accent + boundary tone pairs
// (what speak realizes, speech/f0_contour.h), information structure after Steedman, discourse
// status after Prince, the semantic classes of the gesture rules, the moods of the grammar.
inline const std::vector<std::string> kPitchAccents = {"H*", "!H*", "L*", "L+H*", "L+!H*", "L*+H", "L*+!H", "H+!H*"};
inline const std::vector<std::string> kBoundaryTones = {"L-L%", "H-H%", "L-H%", "H-L%"};
inline const std::vector<std::string> kInformation = {"theme", "rheme"};
inline const std::vector<std::string> kDiscourseStatus = {"hearer-new", "discourse-new-hearer-old", "old"};
inline const std::vector<std::string> kSemanticClasses = {"concrete", "abstract", "spatializeable", "none"};
inline const std::vector<std::string> kMoods = {"question", "statement", "command"};

// A word as the generator planned it: what it says, what it refers to, and how the
// information structure marks it (§3, §4.1). speak times it and hands it on unchanged
// (speech::Word embeds it), so behave reads the same fields say wrote.
struct PlannedWord {
  std::string text;                      // as spoken, with its capital if sentence-initial
  std::string lemma;                     // "have"
  std::optional<std::string> conceptName;  // JSON "concept": the lexicon concept it realizes
  std::optional<std::string> referent;   // the world entity it refers to: "check1"
  std::optional<std::string> accent;     // ToBI pitch accent: "H*", "L+H*", ... or none
  std::string info = "rheme";            // "theme" or "rheme"
  bool focus = false;                    // marked by the information structure
  std::optional<std::string> status;     // "hearer-new", "discourse-new-hearer-old", "old"
  std::string semanticClass = "none";    // "concrete", "abstract", "spatializeable", "none"
};

struct Word : PlannedWord {
  std::string punctuation;               // what follows the word in the text: "?", ",", ""
};

struct IntonationalPhrase {
  std::vector<Word> words;
  std::string boundary = "L-L%";         // phrase accent + boundary tone: L-L%, H-H%, L-H%
  int nucleus = -1;                      // index in words of the nuclear stress (last accent)
  double pauseAfter = 0;                 // seconds of silence after the phrase, within the turn
};

// The plan's turn header with the mood the grammar chose for it; speak hands it on
// unchanged (speech::Turn embeds it).
struct UtteranceHeader : dialogue::TurnHeader {
  std::string mood;                      // "question" (yes/no), "statement", "command"
};

struct Utterance : UtteranceHeader {
  std::string text;                      // the whole turn as a plain string
  std::vector<IntonationalPhrase> phrases;
};

struct Utterances {
  std::string scene;
  std::string language = "en";           // the scene's language (language/languages.h)
  std::vector<Utterance> turns;
};

// English is the default and is not written, so files from before languages read the same.
inline bool isNotEnglish(const Utterances& u) { return u.language != "en"; }

constexpr auto jsonFields(const PlannedWord*) {
  using W = PlannedWord;
  return std::tuple{jsonField("text", &W::text), jsonField("lemma", &W::lemma),
                    jsonField("concept", &W::conceptName), jsonField("referent", &W::referent),
                    jsonField("accent", &W::accent), jsonField("info", &W::info),
                    jsonField("focus", &W::focus), jsonField("status", &W::status),
                    jsonField("semanticClass", &W::semanticClass)};
}
constexpr auto jsonFields(const Word*) {
  return std::tuple{jsonBase<PlannedWord>(), jsonField("punctuation", &Word::punctuation)};
}
constexpr auto jsonFields(const IntonationalPhrase*) {
  return std::tuple{jsonField("words", &IntonationalPhrase::words), jsonField("boundary", &IntonationalPhrase::boundary),
                    jsonField("nucleus", &IntonationalPhrase::nucleus),
                    jsonField("pauseAfter", &IntonationalPhrase::pauseAfter)};
}
constexpr auto jsonFields(const UtteranceHeader*) {
  return std::tuple{jsonBase<dialogue::TurnHeader>(), jsonField("mood", &UtteranceHeader::mood)};
}
constexpr auto jsonFields(const Utterance*) {
  return std::tuple{jsonBase<UtteranceHeader>(), jsonField("text", &Utterance::text),
                    jsonField("phrases", &Utterance::phrases)};
}
constexpr auto jsonFields(const Utterances*) {
  return std::tuple{jsonField("scene", &Utterances::scene), jsonFieldIf("language", &Utterances::language, isNotEnglish),
                    jsonField("turns", &Utterances::turns)};
}

void writeUtterances(const std::filesystem::path& path, const Utterances& u);

// Reads utterances.json strictly (core/json_strict.h): besides the fields and their types,
// every word's accent, information, status and class from the vocabularies above, a phrase
// with words and its nucleus among them, a boundary tone, a turn in its place with something
// to say, and speakers who are agents of `scene` (when given). A missing file names 'animconv say'.
Utterances readUtterances(const std::filesystem::path& path, const scene::Scene* scene = nullptr);
Utterances parseUtterances(const JsonNode& root, const scene::Scene* scene = nullptr);

// The checks of a word's information fields (accent, info, status, semanticClass) on its
// node, shared with speech.json, whose words carry the same.
void checkWordInformation(const JsonNode& word);
// A turn's act, mood, speaker and addressee on its node (utterances.json and speech.json).
void checkTurnHeader(const JsonNode& turn, const scene::Scene* scene);

}  // namespace animconv::language
