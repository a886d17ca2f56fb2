#include "speech/phrase_synthesis.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "speech/wav_file.h"

namespace animconv::speech {

namespace {

Word timelineWord(const language::Word& w) {
  Word out;
  static_cast<language::PlannedWord&>(out) = w;
  return out;
}

// The syllable a word's pitch accent goes on: its lexically stressed one (the first, for a
// compound or a token Festival reads as several words), else its first.
int accentedSyllable(const std::vector<int>& syllables, const FestivalPhrase& fp) {
  for (size_t k = 0; k < syllables.size(); ++k)
    if (fp.syllables[static_cast<size_t>(syllables[k])].stressed) return static_cast<int>(k);
  return -1;
}

ContourSyllable contourSyllable(const FestivalPhrase& fp, const FestivalSyllable& s) {
  ContourSyllable c;
  c.start = fp.segments[static_cast<size_t>(s.segments.front())].start;
  c.end = fp.segments[static_cast<size_t>(s.segments.back())].end;
  c.voicedStart = c.start;
  c.voicedEnd = c.end;
  // The voiced stretch of the syllable, as in Jilka, Möhler & Dogil's voicing intervals.
  auto voiced = [&](int i) { return fp.segments[static_cast<size_t>(i)].voiced; };
  auto first = std::find_if(s.segments.begin(), s.segments.end(), voiced);
  auto last = std::find_if(s.segments.rbegin(), s.segments.rend(), voiced);
  if (first != s.segments.end()) {
    c.voicedStart = fp.segments[static_cast<size_t>(*first)].start;
    c.voicedEnd = fp.segments[static_cast<size_t>(*last)].end;
  }
  return c;
}

}  // namespace

void shiftPhrase(Phrase& phrase, double dt) {
  phrase.start += dt;
  phrase.end += dt;
  if (phrase.nuclearStress) *phrase.nuclearStress += dt;
  for (Word& w : phrase.words) {
    w.start += dt;
    w.end += dt;
    if (w.accentPeak) *w.accentPeak += dt;
    for (Syllable& s : w.syllables) {
      s.start += dt;
      s.end += dt;
      s.vowelStart += dt;
      s.vowelEnd += dt;
      for (Phoneme& p : s.phonemes) {
        p.start += dt;
        p.end += dt;
      }
    }
  }
}

SpokenPhrase speakPhrase(FestivalEngine& festival, const language::IntonationalPhrase& ip,
                         const PitchRange& range, const BoundaryHeights& heights, double durationStretch,
                         int sampleRate, const std::string& turn) {
  std::string text;
  for (const auto& w : ip.words) text += (text.empty() ? "" : " ") + w.text;
  FestivalPhrase fp;
  if (!festival.analyse(text, durationStretch, fp))
    throw InputError(turn + ": Festival cannot say '" + text + "'");
  if (fp.wordsPerToken.size() != ip.words.size())
    throw InputError(turn + ": Festival reads '" + text + "' as " + std::to_string(fp.wordsPerToken.size()) +
                     " words, not " + std::to_string(ip.words.size()));

  // Each input word's syllables (indices into fp.syllables).
  std::vector<std::vector<int>> wordSyllables(ip.words.size());
  for (size_t k = 0; k < fp.syllables.size(); ++k)
    if (!fp.syllables[k].segments.empty())
      wordSyllables[static_cast<size_t>(fp.syllables[k].token)].push_back(static_cast<int>(k));
  for (size_t w = 0; w < ip.words.size(); ++w)
    if (wordSyllables[w].empty()) throw InputError(turn + ": Festival finds nothing to say in '" + ip.words[w].text + "'");

  // The contour: every syllable, the accented ones carrying their word's accent.
  ContourPhrase cp;
  cp.boundary = ip.boundary;
  cp.start = 0;
  cp.end = fp.segments.empty() ? 0 : fp.segments.back().end;
  std::vector<int> contourIndex(fp.syllables.size(), -1);
  for (size_t k = 0; k < fp.syllables.size(); ++k)
    if (!fp.syllables[k].segments.empty()) {
      contourIndex[k] = static_cast<int>(cp.syllables.size());
      cp.syllables.push_back(contourSyllable(fp, fp.syllables[k]));
    }
  std::vector<int> accentSyl(ip.words.size(), -1);
  for (size_t w = 0; w < ip.words.size(); ++w) {
    int stressed = accentedSyllable(wordSyllables[w], fp);
    accentSyl[w] = stressed < 0 ? 0 : stressed;
    if (ip.words[w].accent)
      cp.syllables[static_cast<size_t>(contourIndex[static_cast<size_t>(wordSyllables[w][static_cast<size_t>(accentSyl[w])])])]
          .accent = ip.words[w].accent;
  }
  Contour contour;
  try {
    contour = tobiContour(cp, range, heights);
  } catch (const Error& e) {
    throw InputError(turn + ": " + e.message());
  }
  SynthesizedAudio audio = festival.speak(contour.targets);
  std::vector<int16_t> samples = resample(audio.samples, audio.sampleRate, sampleRate);

  // Trim Festival's edge pauses: the phrase's audio runs from its first phone to its last.
  size_t first = 0, last = fp.segments.size();
  while (first < fp.segments.size() && fp.segments[first].symbol == "pau") ++first;
  while (last > first && fp.segments[last - 1].symbol == "pau") --last;
  auto sampleAt = [&](double t) {
    return std::min(samples.size(), static_cast<size_t>(std::llround(std::max(0.0, t) * sampleRate)));
  };
  size_t cutStart = sampleAt(fp.segments[first].start), cutEnd = sampleAt(fp.segments[last - 1].end);
  // Every time on the timeline is a whole sample, so the WAV and the timeline agree exactly.
  auto local = [&](double t) {
    auto s = static_cast<double>(sampleAt(t)) - static_cast<double>(cutStart);
    return std::clamp(s, 0.0, static_cast<double>(cutEnd - cutStart)) / sampleRate;
  };

  SpokenPhrase out;
  out.samples.assign(samples.begin() + static_cast<std::ptrdiff_t>(cutStart),
                     samples.begin() + static_cast<std::ptrdiff_t>(cutEnd));
  for (size_t i = first; i < last; ++i) {
    const FestivalSegment& s = fp.segments[i];
    out.phonemes.push_back({s.symbol, local(s.start), local(s.end)});
    if (s.symbol == "pau") out.pauses.push_back({local(s.start), local(s.end), -1, "phrase"});
  }
  Phrase& phrase = out.phrase;
  phrase.boundary = ip.boundary;
  phrase.nucleus = ip.nucleus;
  if (phrase.nucleus < 0)  // the nuclear stress is the phrase's last accent
    for (size_t w = 0; w < ip.words.size(); ++w)
      if (ip.words[w].accent) phrase.nucleus = static_cast<int>(w);
  for (size_t w = 0; w < ip.words.size(); ++w) {
    Word word = timelineWord(ip.words[w]);
    word.stressedSyllable = accentedSyllable(wordSyllables[w], fp);
    for (int k : wordSyllables[w]) {
      const FestivalSyllable& fs = fp.syllables[static_cast<size_t>(k)];
      Syllable syl;
      syl.stressed = fs.stressed;
      for (int si : fs.segments) {
        const FestivalSegment& s = fp.segments[static_cast<size_t>(si)];
        syl.phonemes.push_back({s.symbol, local(s.start), local(s.end)});
      }
      syl.start = syl.phonemes.front().start;
      syl.end = syl.phonemes.back().end;
      // The nucleus: its vowel, or the voiced stretch when the syllable has none.
      const ContourSyllable& c = cp.syllables[static_cast<size_t>(contourIndex[static_cast<size_t>(k)])];
      syl.vowelStart = local(c.voicedStart);
      syl.vowelEnd = local(c.voicedEnd);
      for (int si : fs.segments)
        if (fp.segments[static_cast<size_t>(si)].vowel) {
          syl.vowelStart = local(fp.segments[static_cast<size_t>(si)].start);
          syl.vowelEnd = local(fp.segments[static_cast<size_t>(si)].end);
          break;
        }
      word.syllables.push_back(std::move(syl));
    }
    word.start = word.syllables.front().start;
    word.end = word.syllables.back().end;
    if (word.accent) {
      int k = contourIndex[static_cast<size_t>(wordSyllables[w][static_cast<size_t>(accentSyl[w])])];
      if (auto t = contour.starredTimes[static_cast<size_t>(k)]) word.accentPeak = local(*t);
    }
    phrase.words.push_back(std::move(word));
  }
  phrase.start = phrase.words.front().start;
  phrase.end = phrase.words.back().end;
  if (phrase.nucleus >= 0 && phrase.nucleus < static_cast<int>(phrase.words.size())) {
    const Word& n = phrase.words[static_cast<size_t>(phrase.nucleus)];
    phrase.nuclearStress = n.syllables[static_cast<size_t>(accentSyl[static_cast<size_t>(phrase.nucleus)])].vowelStart;
  }
  return out;
}

}  // namespace animconv::speech
