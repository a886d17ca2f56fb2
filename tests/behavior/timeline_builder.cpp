#include "timeline_builder.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace animconv::test {

namespace {
const std::set<std::string> kVowels = {"aa", "ae", "ah", "ao", "aw", "ax", "axr", "ay", "eh", "er",
                                       "ey", "ih", "iy", "ow", "oy", "uh", "uw"};
}

speech::Timeline buildTimeline(const std::vector<TurnSpec>& turns, double phoneme, double phrasePause,
                               double turnGap) {
  speech::Timeline t;
  t.scene = "test";
  double clock = 0.2;
  for (size_t ti = 0; ti < turns.size(); ++ti) {
    const TurnSpec& spec = turns[ti];
    speech::Turn turn;
    turn.index = static_cast<int>(ti);
    turn.speaker = spec.speaker;
    turn.addressee = spec.addressee;
    turn.act = spec.act;
    turn.mood = spec.mood;
    turn.start = clock;
    for (size_t pi = 0; pi < spec.phrases.size(); ++pi) {
      const PhraseSpec& ps = spec.phrases[pi];
      speech::Phrase phrase;
      phrase.boundary = ps.boundary;
      phrase.start = clock;
      for (const WordSpec& ws : ps.words) {
        speech::Word w;
        w.text = ws.text;
        w.lemma = ws.text;
        if (ws.accent) w.accent = "H*";
        w.start = clock;
        speech::Syllable syl;
        syl.start = clock;
        syl.stressed = true;
        for (const auto& sym : ws.phonemes) {
          syl.phonemes.push_back({sym, clock, clock + phoneme});
          if (kVowels.count(sym) && syl.vowelEnd == 0) {
            syl.vowelStart = clock;
            syl.vowelEnd = clock + phoneme;
          }
          clock += phoneme;
        }
        syl.end = clock;
        w.end = clock;
        w.stressedSyllable = 0;
        if (ws.accent) w.accentPeak = 0.5 * (syl.vowelStart + syl.vowelEnd);
        w.syllables.push_back(syl);
        phrase.words.push_back(w);
        if (ws.accent) {
          phrase.nucleus = static_cast<int>(phrase.words.size()) - 1;
          phrase.nuclearStress = syl.vowelStart;
        }
      }
      phrase.end = clock;
      turn.phrases.push_back(phrase);
      if (pi + 1 < spec.phrases.size()) {
        t.pauses.push_back({clock, clock + phrasePause, turn.index, "phrase"});
        clock += phrasePause;
      }
    }
    turn.end = clock;
    t.turns.push_back(turn);
    if (ti + 1 < turns.size()) {
      t.pauses.push_back({clock, clock + turnGap, -1, "turn"});
      clock += turnGap;
    }
  }
  t.duration = clock + 0.5;
  return t;
}

scene::Scene bankScene(const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in("scenes/bank.json");
  std::stringstream text;
  text << in.rdbuf();
  if (!edit) return scene::loadSceneText(text.str(), "scenes/bank.json");
  nlohmann::json j = nlohmann::json::parse(text.str());
  edit(j);
  return scene::loadSceneText(j.dump(2), "test-scene.json");
}

speech::Timeline questionAndAnswer() {
  return buildTimeline({
      {"Gilbert", "George", "ask", "question",
       {{{{"do", {"d", "uw"}}, {"you", {"y", "uw"}}, {"have", {"hh", "ae", "v"}}, {"a", {"ax"}},
          {"blank", {"b", "l", "ae", "ng", "k"}, true}, {"check", {"ch", "eh", "k"}, true}},
         "H-H%"}}},
      {"George", "Gilbert", "answer", "statement",
       {{{{"yes", {"y", "eh", "s"}, true}}, "L-L%"},
        {{{"I", {"ay"}}, {"have", {"hh", "ae", "v"}}, {"a", {"ax"}}, {"blank", {"b", "l", "ae", "ng", "k"}, true},
          {"check", {"ch", "eh", "k"}, true}},
         "L-L%"}}},
  });
}

}  // namespace animconv::test
