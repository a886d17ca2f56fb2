#include "language/realize.h"

#include <cctype>

#include "language/languages.h"
#include "language/turn_plan.h"

namespace animconv::language {

namespace {

// The word with its first letter a capital: ASCII, or a UTF-8 letter of Latin-1 ("è" -> "È").
void capitalize(std::string& word) {
  if (word.empty()) return;
  auto lead = static_cast<unsigned char>(word[0]);
  if (lead == 0xC3 && word.size() > 1) {
    auto second = static_cast<unsigned char>(word[1]);
    if (second >= 0xA0 && second <= 0xBE && second != 0xB7) word[1] = static_cast<char>(second - 0x20);
    return;
  }
  word[0] = static_cast<char>(std::toupper(lead));
}

// Sentence-initial capital; the comma after a particle or a vocative, the final stop or
// question mark.
void punctuate(std::vector<IntonationalPhrase>& phrases, const TurnPlan& plan) {
  if (phrases.empty() || phrases.front().words.empty()) return;
  capitalize(phrases.front().words.front().text);
  for (size_t i = 0; i < phrases.size(); ++i) {
    if (phrases[i].words.empty()) continue;
    bool last = i + 1 == phrases.size();
    std::string& mark = phrases[i].words.back().punctuation;
    if (last) mark = plan.mood == "question" ? "?" : ".";
    else if (plan.phrases[i].role == PhraseRole::Particle || plan.phrases[i].role == PhraseRole::Vocative) mark = ",";
  }
}

std::string textOf(const std::vector<IntonationalPhrase>& phrases) {
  std::string text;
  for (const auto& p : phrases)
    for (const auto& w : p.words) text += (text.empty() ? "" : " ") + w.text + w.punctuation;
  return text;
}

}  // namespace

Utterances realize(const scene::Scene& scene, const dialogue::Dialogue& d) {
  Utterances u;
  u.scene = scene.name;
  const Language& language = languageOf(scene);
  language.checkLexicon(scene);
  u.language = language.code;
  DiscourseModel model;
  for (size_t i = 0; i < d.turns.size(); ++i) {
    const dialogue::Turn& turn = d.turns[i];
    std::unique_ptr<Grammar> g = language.grammar(scene, model, turn.speaker, turn.addressee);
    TurnPlan plan = sayTurn(*g, turn, i == 0 ? nullptr : &d.turns[i - 1]);
    assignInformationStructure(plan, turn.act, model);
    Utterance utt;
    static_cast<dialogue::TurnHeader&>(utt) = turn;
    utt.mood = plan.mood;
    utt.phrases = placeIntonation(plan, language.prosody);
    punctuate(utt.phrases, plan);
    utt.text = textOf(utt.phrases);
    u.turns.push_back(std::move(utt));
    model.endTurn();
  }
  return u;
}

std::string transcript(const Utterances& u) {
  std::string out;
  for (const auto& t : u.turns) out += t.speaker + ": " + t.text + "\n";
  return out;
}

}  // namespace animconv::language
