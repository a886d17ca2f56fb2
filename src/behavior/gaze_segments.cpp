#include "behavior/gaze_segments.h"

#include <algorithm>

namespace animconv::behavior {

namespace {

struct Located {
  const speech::Phoneme* phoneme;
  const speech::Word* word;
  int phrase, wordIndex, syllable;
};

bool isAccentedSegmentStart(const std::vector<Located>& ps, size_t i) {
  const Located& p = ps[i];
  if (!p.word->accent) return false;
  const int stressed = std::max(0, p.word->stressedSyllable);
  if (p.syllable != stressed) return false;
  return i == 0 || ps[i - 1].word != p.word || ps[i - 1].syllable != p.syllable;
}

}  // namespace

std::vector<GazeEvent> gazeEvents(const speech::Timeline& t) {
  std::vector<GazeEvent> out;
  for (size_t ti = 0; ti < t.turns.size(); ++ti) {
    const speech::Turn& turn = t.turns[ti];
    std::vector<Located> ps;
    for (const auto& ref : speech::phonemesOf(turn)) {
      const auto& word = turn.phrases[ref.phrase].words[ref.word];
      ps.push_back({ref.phoneme, &word, ref.phrase, ref.word, ref.syllable});
    }
    if (ps.empty()) continue;
    std::vector<size_t> accents;
    for (size_t i = 0; i < ps.size(); ++i)
      if (isAccentedSegmentStart(ps, i)) accents.push_back(i);
    const std::string next = ti + 1 < t.turns.size() ? t.turns[ti + 1].speaker : "";
    const bool isShort = turn.end - turn.start < kShortTurn;
    const bool isQuestion = turn.mood == "question";
    const bool isAnswer = turn.act == "answer";
    // The question's end: its last syllable. The answer goes on after its first accented word.
    size_t lastSyllable = ps.size() - 1;
    while (lastSyllable > 0 && ps[lastSyllable - 1].word == ps.back().word &&
           ps[lastSyllable - 1].syllable == ps.back().syllable)
      --lastSyllable;
    std::optional<size_t> answerAt;
    if (isAnswer && !accents.empty())
      for (size_t i = accents.front(); i < ps.size(); ++i)
        if (ps[i].word != ps[accents.front()].word) { answerAt = i; break; }

    size_t before = out.size();
    for (size_t i = 0; i < ps.size(); ++i) {
      GazeEvent e;
      e.time = ps[i].phoneme->start;
      e.end = ps[i].phoneme->end;
      e.turn = static_cast<int>(ti);
      e.speaker = turn.speaker;
      e.listener = turn.addressee;
      e.nextSpeaker = next;
      e.symbol = ps[i].phoneme->symbol;
      e.word = ps[i].word->text;
      e.turnStart = i == 0;
      e.shortTurn = i == 0 && isShort;
      e.beginningOfTurn = i == 0 && !isShort && (accents.empty() || accents.front() > 0);
      e.accent = std::find(accents.begin(), accents.end(), i) != accents.end();
      e.question = isQuestion && i == lastSyllable;
      e.answer = answerAt && *answerAt == i;
      e.endOfTurn = !accents.empty() && i == accents.back();
      out.push_back(e);
    }
    // Within-turn pauses, between the turn's intonational phrases.
    for (const auto& pause : t.pauses) {
      const bool inside = pause.turn >= 0 ? pause.turn == turn.index
                                         : pause.start >= turn.start && pause.end <= turn.end + 1e-6;
      if (pause.kind != "phrase" || !inside) continue;
      GazeEvent e;
      e.time = pause.start;
      e.end = pause.end;
      e.turn = static_cast<int>(ti);
      e.speaker = turn.speaker;
      e.listener = turn.addressee;
      e.nextSpeaker = next;
      e.symbol = "pau";
      e.withinTurnPause = true;
      out.push_back(e);
    }
    std::stable_sort(out.begin() + before, out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  }
  return out;
}

}  // namespace animconv::behavior
