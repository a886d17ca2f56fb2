#include "language/utterances.h"

#include "core/error.h"
#include "core/json_io.h"
#include "core/json_strict.h"
#include "dialogue/dialogue.h"

namespace animconv::language {

namespace {

// An optional string member that is null or one of `allowed`.
void optionalOneOf(const JsonNode& parent, const char* key, const std::vector<std::string>& allowed) {
  if (auto n = parent.find(key); n && !n->isNull()) n->asEnum(allowed);
}

}  // namespace

void writeUtterances(const std::filesystem::path& path, const Utterances& u) {
  writeJsonAtomic(path, Json(u));
}

void checkWordInformation(const JsonNode& word) {
  if (word["text"].asString().empty()) word["text"].fail("expected the word as spoken, not an empty string");
  optionalOneOf(word, "accent", kPitchAccents);
  word["info"].asEnum(kInformation);
  optionalOneOf(word, "status", kDiscourseStatus);
  word["semanticClass"].asEnum(kSemanticClasses);
}

void checkTurnHeader(const JsonNode& turn, const scene::Scene* scene) {
  turn["act"].asEnum(dialogue::kDialogueActs);
  turn["mood"].asEnum(kMoods);
  const std::string speaker = turn["speaker"].asString(), addressee = turn["addressee"].asString();
  if (scene) {
    std::vector<std::string> agents;
    for (const auto& a : scene->agents) agents.push_back(a.name);
    requireAgent(turn["speaker"], speaker, agents);
    requireAgent(turn["addressee"], addressee, agents);
  }
  if (speaker == addressee) turn["addressee"].fail("expected the other agent, not the speaker");
}

Utterances parseUtterances(const JsonNode& root, const scene::Scene* scene) {
  const Utterances u = readStrict<Utterances>(root);
  if (scene && u.language != scene->language)
    (root.has("language") ? root["language"] : root)
        .fail("the utterances are in '" + u.language + "', the scene's language is '" + scene->language +
              "'; run 'animconv say' again");
  const JsonNode turns = root["turns"];
  for (size_t t = 0; t < u.turns.size(); ++t) {
    const Utterance& turn = u.turns[t];
    const JsonNode tn = turns.at(t);
    if (turn.index != static_cast<int>(t)) tn["index"].fail("expected " + std::to_string(t) + ", the turn's place in the list");
    checkTurnHeader(tn, scene);
    if (turn.phrases.empty()) tn["phrases"].fail("expected at least one intonational phrase: the turn has nothing to say");
    const JsonNode phrases = tn["phrases"];
    for (size_t p = 0; p < turn.phrases.size(); ++p) {
      const IntonationalPhrase& phrase = turn.phrases[p];
      const JsonNode pn = phrases.at(p);
      if (phrase.words.empty()) pn["words"].fail("expected at least one word");
      pn["boundary"].asEnum(kBoundaryTones);
      pn["nucleus"].asInt(-1, static_cast<int64_t>(phrase.words.size()) - 1);
      pn["pauseAfter"].asNumber(0, 60);
      const JsonNode words = pn["words"];
      for (size_t w = 0; w < phrase.words.size(); ++w) checkWordInformation(words.at(w));
    }
  }
  return u;
}

Utterances readUtterances(const std::filesystem::path& path, const scene::Scene* scene) {
  const auto doc = readJsonDocument(path, "say");
  return parseUtterances(doc->root(), scene);
}

}  // namespace animconv::language
