#include "speech_measures.h"

#include <algorithm>
#include <cctype>

namespace animconv::test {

TurnEnding turnEnding(const std::vector<PitchFrame>& track, const speech::Turn& turn) {
  std::vector<PitchFrame> voiced = voicedBetween(track, turn.start, turn.end);
  TurnEnding e;
  auto lastFrames = [&](size_t n) {  // frames of 10 ms
    n = std::min(n, voiced.size());
    return medianF0(std::vector<PitchFrame>(voiced.end() - static_cast<std::ptrdiff_t>(n), voiced.end()));
  };
  e.endMedian = lastFrames(20);
  e.finalMedian = lastFrames(5);
  e.bodyMedian = medianF0(voicedBetween(track, turn.start, turn.end - 0.3));
  return e;
}

NuclearEnding nuclearEnding(const std::vector<PitchFrame>& track, const speech::Phrase& phrase) {
  NuclearEnding e;
  if (phrase.nucleus < 0) return e;
  const speech::Word& w = phrase.words[static_cast<size_t>(phrase.nucleus)];
  const speech::Syllable& s = w.syllables[static_cast<size_t>(std::max(0, w.stressedSyllable))];
  e.nucleusMedian = medianF0(voicedBetween(track, s.vowelStart, s.vowelEnd));
  std::vector<PitchFrame> voiced = voicedBetween(track, phrase.start, phrase.end);
  const size_t n = std::min<size_t>(6, voiced.size());
  e.finalMedian = medianF0(std::vector<PitchFrame>(voiced.end() - static_cast<std::ptrdiff_t>(n), voiced.end()));
  return e;
}

double wordPeak(const std::vector<PitchFrame>& track, const speech::Word& word) {
  return peakF0(voicedBetween(track, word.start, word.end));
}

bool isContentWord(const speech::Word& word) { return word.conceptName.has_value(); }

language::Word makeWord(const std::string& text, const std::string& conceptName, const std::string& accent) {
  language::Word w;
  w.text = text;
  w.lemma = text;
  for (char& c : w.lemma) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!conceptName.empty()) w.conceptName = conceptName;
  if (!accent.empty()) w.accent = accent;
  return w;
}

}  // namespace animconv::test
