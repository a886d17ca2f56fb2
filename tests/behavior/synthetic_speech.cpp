#include "synthetic_speech.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace animconv::test {

namespace {

const std::set<std::string> kVowels = {"aa", "ae", "ah", "ao", "aw", "ax", "axr", "ay", "eh", "er",
                                       "ey", "ih", "iy", "ow", "oy", "uh", "uw"};

// The word's one stressed syllable from `start`: k-eh-k over its duration, or its phonemes.
speech::Syllable syllableOf(const SynWord& sw, double start, double phonemeLength) {
  speech::Syllable s;
  s.start = start;
  s.stressed = true;
  if (sw.phonemes.empty()) {
    s.end = start + sw.duration;
    s.vowelStart = start + kVowelOffset * sw.duration;
    s.vowelEnd = start + 0.8 * sw.duration;
    s.phonemes = {{"k", s.start, s.vowelStart}, {"eh", s.vowelStart, s.vowelEnd}, {"k", s.vowelEnd, s.end}};
    return s;
  }
  double clock = start;
  for (const auto& sym : sw.phonemes) {
    s.phonemes.push_back({sym, clock, clock + phonemeLength});
    if (kVowels.count(sym) && s.vowelEnd == 0) {
      s.vowelStart = clock;
      s.vowelEnd = clock + phonemeLength;
    }
    clock += phonemeLength;
  }
  s.end = clock;
  return s;
}

}  // namespace

SynWord spelled(std::string text, std::vector<std::string> phonemes, bool accented) {
  SynWord w{std::move(text)};
  if (accented) w.accent = "H*";
  w.phonemes = std::move(phonemes);
  return w;
}

speech::Timeline makeTimeline(const std::vector<SynTurn>& turns, double start, double phonemeLength) {
  speech::Timeline t;
  t.scene = "bank";
  double clock = start;
  for (size_t i = 0; i < turns.size(); ++i) {
    const SynTurn& st = turns[i];
    if (i > 0) {
      t.pauses.push_back({clock, clock + st.gapBefore, -1, "turn"});
      clock += st.gapBefore;
    }
    speech::Turn turn;
    turn.index = static_cast<int>(i);
    turn.speaker = st.speaker;
    turn.addressee = st.addressee;
    turn.act = st.act;
    turn.mood = st.mood;
    turn.start = clock;
    for (size_t p = 0; p < st.phrases.size(); ++p) {
      const SynPhrase& sp = st.phrases[p];
      speech::Phrase phrase;
      phrase.boundary = sp.boundary;
      phrase.start = clock;
      for (const SynWord& sw : sp.words) {
        speech::Word w;
        w.text = sw.text;
        w.lemma = sw.text;
        if (!sw.conceptName.empty()) w.conceptName = sw.conceptName;
        if (!sw.accent.empty()) w.accent = sw.accent;
        if (!sw.status.empty()) w.status = sw.status;
        if (!sw.referent.empty()) w.referent = sw.referent;
        w.semanticClass = sw.semanticClass;
        w.info = sw.info;
        w.start = clock;
        const speech::Syllable s = syllableOf(sw, clock, phonemeLength);
        w.end = s.end;
        w.syllables = {s};
        w.stressedSyllable = 0;
        if (w.accent) w.accentPeak = std::min(s.vowelStart + 0.05, 0.5 * (s.vowelStart + s.vowelEnd));
        if (!turn.text.empty()) turn.text += ' ';
        turn.text += w.text;
        phrase.words.push_back(w);
        clock = w.end;
      }
      phrase.end = clock;
      for (int k = static_cast<int>(phrase.words.size()) - 1; k >= 0; --k)
        if (phrase.words[k].accent) {
          phrase.nucleus = k;
          phrase.nuclearStress = phrase.words[k].syllables[0].vowelStart;
          break;
        }
      turn.phrases.push_back(phrase);
      if (p + 1 < st.phrases.size()) {
        t.pauses.push_back({clock, clock + sp.pauseAfter, turn.index, "phrase"});
        clock += sp.pauseAfter;
      }
    }
    turn.end = clock;
    t.turns.push_back(turn);
  }
  t.duration = clock + 0.5;
  return t;
}

speech::Timeline asSpeakWritesIt(speech::Timeline t) {
  for (auto& turn : t.turns) {
    const bool question = !turn.phrases.empty() && turn.phrases.back().boundary == "H-H%";
    turn.act = question ? "ask" : "inform";
    turn.mood = question ? "question" : "statement";
    turn.wav = (turn.index < 10 ? "turn-0" : "turn-") + std::to_string(turn.index) + ".wav";
  }
  return t;
}

WordAt findWord(const speech::Timeline& t, int turn, const std::string& text) {
  const auto& tr = t.turns.at(turn);
  for (size_t p = 0; p < tr.phrases.size(); ++p)
    for (size_t w = 0; w < tr.phrases[p].words.size(); ++w)
      if (tr.phrases[p].words[w].text == text)
        return {static_cast<int>(p), static_cast<int>(w), &tr.phrases[p].words[w]};
  throw std::runtime_error("no word '" + text + "' in turn " + std::to_string(turn));
}

std::vector<SynTurn> bankDialogue() {
  const std::string G = "Gilbert", R = "George";
  auto plain = [](std::string t) { return SynWord{std::move(t)}; };
  SynWord yes{"Yes", "", "H*", "", "none", "rheme"};
  // "Do you have a blank CHECK?": the hearer-new check, with a secondary accent on "blank".
  SynTurn t0{G, R, {{{plain("Do"), plain("you"), SynWord{"have", "have", "", "hearer-new"}, plain("a"),
                      SynWord{"blank", "blank", "H*", "hearer-new", "none", "rheme", "check1"},
                      SynWord{"check", "check", "H*", "hearer-new", "concrete", "rheme", "check1", 0.4}},
                     "H-H%"}}};
  SynTurn t1{R, G, {{{yes}, "L-H%"},
                    {{plain("I"), SynWord{"have", "have", "", "", "none", "theme"}, plain("a"),
                      SynWord{"blank", "blank", "", "old", "none", "theme", "check1"},
                      SynWord{"check", "check", "H*", "old", "concrete", "rheme", "check1", 0.4}}}}};
  SynTurn t2{G, R, {{{plain("Do"), plain("you"), SynWord{"have", "have", "", "old"}, plain("an"),
                      SynWord{"account", "account", "H*", "hearer-new", "abstract", "rheme", "account1", 0.45},
                      plain("for"), plain("the"), SynWord{"check", "check", "", "old", "concrete", "theme", "check1"}},
                     "H-H%"}}};
  SynTurn t3{R, G, {{{yes}, "L-H%"},
                    {{plain("I"), SynWord{"have", "have", "", "", "none", "theme"}, plain("an"),
                      SynWord{"account", "account", "H*", "old", "abstract", "rheme", "account1", 0.45}, plain("for"),
                      plain("the"), SynWord{"check", "check", "", "old", "concrete", "theme", "check1"}}}}};
  SynTurn t4{G, R, {{{plain("Does"), plain("the"), SynWord{"account", "account", "", "old", "abstract", "theme", "account1"},
                      SynWord{"contain", "contain", "", "hearer-new", "none", "rheme"}, plain("at"), plain("least"),
                      SynWord{"fifty", "", "H*", "discourse-new-hearer-old", "none", "rheme"},
                      SynWord{"dollars", "dollar", "", "discourse-new-hearer-old", "none", "rheme"}},
                     "H-H%"}}};
  SynTurn t5{R, G, {{{yes}, "L-H%"},
                    {{plain("the"), SynWord{"account", "account", "", "old", "abstract", "theme", "account1"},
                      SynWord{"contains", "contain", "", "", "none", "theme"},
                      SynWord{"eighty", "", "H*", "discourse-new-hearer-old", "none", "rheme"},
                      SynWord{"dollars", "dollar", "", "discourse-new-hearer-old", "none", "rheme"}}}}};
  // "Get the check made OUT to you for fifty dollars, and then I can WITHDRAW fifty dollars for you."
  SynTurn t6{G, R, {{{SynWord{"Get", "get"}, plain("the"), SynWord{"check", "check", "", "old", "concrete", "theme", "check1"},
                      SynWord{"made", "make-out", "", "hearer-new", "concrete", "rheme"},
                      SynWord{"out", "make-out", "H*", "hearer-new", "concrete", "rheme"}, plain("to"), plain("you"), plain("for"),
                      SynWord{"fifty", "", "", "old", "none", "rheme", "amount50"},
                      SynWord{"dollars", "dollar", "", "old", "none", "rheme", "amount50"}},
                     "L-H%"},
                    {{plain("and"), plain("then"), plain("I"), plain("can"),
                      SynWord{"withdraw", "withdraw", "H*", "hearer-new", "abstract", "rheme", "", 0.45},
                      SynWord{"fifty", "", "", "old", "none", "rheme", "amount50"},
                      SynWord{"dollars", "dollar", "", "old", "none", "rheme", "amount50"}, plain("for"), plain("you")}}}};
  SynTurn t7{R, G, {{{SynWord{"All", "", "H*"}, SynWord{"right", ""}}, "L-H%"},
                    {{SynWord{"let's", ""}, SynWord{"get", "get"}, plain("the"),
                      SynWord{"check", "check", "", "old", "concrete", "theme", "check1"},
                      SynWord{"made", "make-out", "", "old", "concrete", "rheme"},
                      SynWord{"out", "make-out", "H*", "old", "concrete", "rheme"}, plain("to"), plain("me"), plain("for"),
                      SynWord{"fifty", "", "", "old", "none", "rheme", "amount50"},
                      SynWord{"dollars", "dollar", "", "old", "none", "rheme", "amount50"}}}}};
  return {t0, t1, t2, t3, t4, t5, t6, t7};
}

speech::Timeline questionAndAnswer() {
  const SynTurn question{
      .speaker = "Gilbert",
      .addressee = "George",
      .phrases = {{{spelled("do", {"d", "uw"}), spelled("you", {"y", "uw"}), spelled("have", {"hh", "ae", "v"}),
                    spelled("a", {"ax"}), spelled("blank", {"b", "l", "ae", "ng", "k"}, true),
                    spelled("check", {"ch", "eh", "k"}, true)},
                   "H-H%"}},
      .act = "ask",
      .mood = "question"};
  const SynTurn answer{
      .speaker = "George",
      .addressee = "Gilbert",
      .phrases = {{{spelled("yes", {"y", "eh", "s"}, true)}, "L-L%", 0.3},
                  {{spelled("I", {"ay"}), spelled("have", {"hh", "ae", "v"}), spelled("a", {"ax"}),
                    spelled("blank", {"b", "l", "ae", "ng", "k"}, true), spelled("check", {"ch", "eh", "k"}, true)},
                   "L-L%"}},
      .act = "answer",
      .mood = "statement"};
  return makeTimeline({question, answer}, 0.2);
}

}  // namespace animconv::test
