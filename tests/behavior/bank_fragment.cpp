#include "bank_fragment.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace animconv::test::fragment {

namespace {

constexpr double kEps = 1e-6;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const speech::Word& word(const speech::Timeline& t, const Fragment::Affirmation& a, int i) {
  return t.turns[a.turn].phrases[a.phrase].words[i];
}

std::string where(const speech::Turn& turn, const std::string& what) {
  return fmt::format("turn {} ({} \"{}\"): {}", turn.index, turn.speaker, turn.text, what);
}

// The first phoneme of the turn's last syllable: where a question's end begins (§4.7).
double lastSyllableStart(const speech::Turn& turn) {
  const auto& w = turn.phrases.back().words.back();
  return w.syllables.empty() ? w.start : w.syllables.back().start;
}

const speech::Word* lastAccented(const speech::Turn& turn) {
  const speech::Word* last = nullptr;
  for (const auto& p : turn.phrases)
    for (const auto& w : p.words)
      if (w.accent) last = &w;
  return last;
}

bool isAffirmationWord(const speech::Word& w) { return lower(w.text) == "yes"; }

}  // namespace

Fragment findFragment(const speech::Timeline& t, const std::string& asker, const std::string& replier) {
  Fragment f;
  f.asker = asker;
  f.replier = replier;
  bool open = false;
  for (const auto& turn : t.turns) {
    if (!open && turn.speaker == asker && turn.mood == "question") open = true;
    if (!open) continue;
    f.turns.push_back(turn.index);
    if (turn.speaker == asker && turn.mood == "question") f.questions.push_back(turn.index);
    const bool reply = turn.speaker == replier && turn.mood == "statement" &&
                       (turn.act == "answer" || turn.act == "accept");
    if (!reply || turn.phrases.empty() || turn.phrases[0].words.empty()) continue;
    f.affirmatives.push_back(turn.index);
    const auto& words = turn.phrases[0].words;
    if (turn.act == "answer" && isAffirmationWord(words[0])) f.affirmations.push_back({turn.index, 0, 0, 0});
    if (turn.act == "accept") {
      if (words.size() >= 2 && lower(words[0].text) == "all" && lower(words[1].text) == "right")
        f.affirmations.push_back({turn.index, 0, 0, 1});
      break;  // the acceptance closes the fragment
    }
  }
  return f;
}

bool browRaised(const behavior::AgentScore& a, double from, double to) {
  auto has = [&](const char* au) {
    return std::any_of(a.face.begin(), a.face.end(), [&](const behavior::FacialAction& x) {
      return x.au == au && x.group == "conversational-signal" && x.start >= from - kEps && x.start < to;
    });
  };
  return has("AU1") && has("AU2");
}

bool nodded(const behavior::AgentScore& a, double from, double to) {
  return std::any_of(a.head.begin(), a.head.end(), [&](const behavior::HeadMove& h) {
    return h.lexeme == "NOD" && h.start >= from - kEps && h.start < to;
  });
}

std::string gazeTargetAt(const behavior::AgentScore& a, double time) {
  const behavior::GazeShift* current = nullptr;
  for (const auto& g : a.gaze)
    if (g.start <= time + kEps) current = &g;
  if (!current) return "";
  if (current->start + current->duration > time + kEps) return "moving";
  return current->target;
}

double pauseEndAfter(const speech::Timeline& t, double phraseEnd) {
  for (const auto& p : t.pauses)
    if (p.start >= phraseEnd - 0.02 && p.start <= phraseEnd + 0.05) return p.end;
  return std::max(phraseEnd + 0.25, t.duration);
}

Failures affirmationSignals(const Fragment& f, const speech::Timeline& t, const behavior::Score& s) {
  Failures out;
  const auto& replier = s.agent(f.replier);
  for (const auto& a : f.affirmations) {
    const double from = word(t, a, a.first).start, to = word(t, a, a.last).end;
    const auto& turn = t.turns[a.turn];
    if (!nodded(replier, from, to)) out.push_back(where(turn, "no nod on the affirmation"));
    if (!browRaised(replier, from, to)) out.push_back(where(turn, "no AU1+AU2 on the affirmation"));
  }
  return out;
}

Failures mutualGazeDuringQuestions(const Fragment& f, const speech::Timeline& t, const behavior::Score& s,
                                   double minShare) {
  Failures out;
  const auto& asker = s.agent(f.asker);
  const auto& replier = s.agent(f.replier);
  auto mutual = [&](double time) {
    return gazeTargetAt(asker, time) == "other" && gazeTargetAt(replier, time) == "other";
  };
  for (int q : f.questions) {
    const auto& turn = t.turns[q];
    const double end = turn.phrases.back().words.back().start;  // before the question's end is marked
    int samples = 0, both = 0;
    for (double time = turn.start; time < end; time += 0.01, ++samples) both += mutual(time);
    const double share = samples ? double(both) / samples : 0;
    if (share < minShare) out.push_back(where(turn, fmt::format("mutual gaze over {:.0f}% of the question", 100 * share)));
    const speech::Word* accent = lastAccented(turn);
    const double at = accent && accent->start < end ? accent->start : end - 0.01;
    if (!mutual(at)) out.push_back(where(turn, fmt::format("no mutual gaze at {:.2f} s, before the question's end", at)));
  }
  return out;
}

Failures questionEnds(const Fragment& f, const speech::Timeline& t, const behavior::Score& s) {
  Failures out;
  const auto& asker = s.agent(f.asker);
  for (int q : f.questions) {
    const auto& turn = t.turns[q];
    const double from = lastSyllableStart(turn);
    const bool up = std::any_of(asker.gaze.begin(), asker.gaze.end(), [&](const behavior::GazeShift& g) {
      return g.target == "up" && g.node == "question" && g.start >= from - kEps && g.start < turn.end;
    });
    if (!up) out.push_back(where(turn, "the asker does not look up at the question's end"));
    const auto& last = turn.phrases.back().words.back();
    if (!browRaised(asker, last.start, last.end)) out.push_back(where(turn, "no AU1+AU2 on the question's last word"));
  }
  return out;
}

Failures blinksAfterAffirmatives(const Fragment& f, const speech::Timeline& t, const behavior::Score& s) {
  Failures out;
  for (int i : f.affirmatives) {
    const auto& turn = t.turns[i];
    const auto& speaker = s.agent(turn.speaker);
    for (const auto& phrase : turn.phrases) {
      if (phrase.boundary != "L-L%") continue;
      const double pauseEnd = pauseEndAfter(t, phrase.end);
      const bool blink = std::any_of(speaker.face.begin(), speaker.face.end(), [&](const behavior::FacialAction& a) {
        return a.au == "AU45" && a.start >= phrase.end - kEps && a.end <= pauseEnd + kEps;
      });
      if (!blink)
        out.push_back(where(turn, fmt::format("no blink that starts and ends in the pause after '{}' ({:.2f}-{:.2f} s)",
                                              phrase.words.back().text, phrase.end, pauseEnd)));
    }
  }
  return out;
}

Failures accentSignals(const Fragment& f, const speech::Timeline& t, const behavior::Score& s,
                       double askerBrowRaiseOnAccent, int minNodded) {
  Failures out;
  for (const std::string& agent : {f.asker, f.replier}) {
    const auto& a = s.agent(agent);
    int nods = 0, both = 0;
    for (int i : f.turns) {
      const auto& turn = t.turns[i];
      if (turn.speaker != agent) continue;
      for (size_t p = 0; p < turn.phrases.size(); ++p)
        for (size_t w = 0; w < turn.phrases[p].words.size(); ++w) {
          const auto& word = turn.phrases[p].words[w];
          if (!word.accent) continue;
          const bool affirmation = std::any_of(f.affirmations.begin(), f.affirmations.end(), [&](const auto& x) {
            return x.turn == i && x.phrase == int(p) && int(w) >= x.first && int(w) <= x.last;
          });
          const bool brow = browRaised(a, word.start, word.end), nod = nodded(a, word.start, word.end);
          if (agent == f.asker && askerBrowRaiseOnAccent >= 1 && !brow)
            out.push_back(where(turn, "no AU1+AU2 on the accented '" + word.text + "'"));
          if (affirmation) continue;
          nods += nod;
          both += nod && brow;
        }
    }
    if (nods < minNodded) out.push_back(fmt::format("{}: {} accented words with a nod in the fragment", agent, nods));
    if (both < 1) out.push_back(agent + ": no accented word with both a nod and a brow raise in the fragment");
  }
  return out;
}

}  // namespace animconv::test::fragment
