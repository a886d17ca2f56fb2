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

namespace {

// Festival's analysis of the phrase's words, which must come back one Festival token per word.
FestivalPhrase analysePhrase(FestivalEngine& festival, const language::IntonationalPhrase& ip, double durationStretch,
                             const std::string& turn) {
  std::string text;
  for (const auto& w : ip.words) text += (text.empty() ? "" : " ") + w.text;
  FestivalPhrase fp;
  if (!festival.analyse(text, durationStretch, fp)) throw InputError(turn + ": Festival cannot say '" + text + "'");
  if (fp.wordsPerToken.size() != ip.words.size())
    throw InputError(turn + ": Festival reads '" + text + "' as " + std::to_string(fp.wordsPerToken.size()) +
                     " words, not " + std::to_string(ip.words.size()));
  return fp;
}

// Each input word's syllables (indices into fp.syllables); every word has one at least.
std::vector<std::vector<int>> wordSyllables(const FestivalPhrase& fp, const language::IntonationalPhrase& ip,
                                            const std::string& turn) {
  std::vector<std::vector<int>> out(ip.words.size());
  for (size_t k = 0; k < fp.syllables.size(); ++k)
    if (!fp.syllables[k].segments.empty())
      out[static_cast<size_t>(fp.syllables[k].token)].push_back(static_cast<int>(k));
  for (size_t w = 0; w < ip.words.size(); ++w)
    if (out[w].empty()) throw InputError(turn + ": Festival finds nothing to say in '" + ip.words[w].text + "'");
  return out;
}

// The phrase for the contour: every syllable, the accented ones carrying their word's accent.
struct PhraseContour {
  ContourPhrase phrase;
  std::vector<int> contourIndex;  // per Festival syllable: its index in phrase.syllables, or -1
  std::vector<int> accentSyl;     // per word: which of its syllables is accented
  int contourSyllable(const std::vector<std::vector<int>>& syllables, size_t word) const {
    return contourIndex[static_cast<size_t>(syllables[word][static_cast<size_t>(accentSyl[word])])];
  }
};

PhraseContour phraseContour(const FestivalPhrase& fp, const language::IntonationalPhrase& ip,
                            const std::vector<std::vector<int>>& syllables) {
  PhraseContour pc;
  ContourPhrase& cp = pc.phrase;
  cp.boundary = ip.boundary;
  cp.start = 0;
  cp.end = fp.segments.empty() ? 0 : fp.segments.back().end;
  pc.contourIndex.assign(fp.syllables.size(), -1);
  for (size_t k = 0; k < fp.syllables.size(); ++k)
    if (!fp.syllables[k].segments.empty()) {
      pc.contourIndex[k] = static_cast<int>(cp.syllables.size());
      cp.syllables.push_back(contourSyllable(fp, fp.syllables[k]));
    }
  pc.accentSyl.assign(ip.words.size(), -1);
  for (size_t w = 0; w < ip.words.size(); ++w) {
    int stressed = accentedSyllable(syllables[w], fp);
    pc.accentSyl[w] = stressed < 0 ? 0 : stressed;
    if (ip.words[w].accent) cp.syllables[static_cast<size_t>(pc.contourSyllable(syllables, w))].accent = ip.words[w].accent;
  }
  return pc;
}

// The phrase's audio runs from its first phone to its last: Festival's edge pauses are cut,
// and every time on the timeline is a whole sample, so the WAV and the timeline agree exactly.
struct Trim {
  size_t first = 0, last = 0;        // the segments kept, [first, last)
  size_t cutStart = 0, cutEnd = 0;   // the samples kept
  int sampleRate = 0;
  size_t total = 0;
  size_t sampleAt(double t) const {
    return std::min(total, static_cast<size_t>(std::llround(std::max(0.0, t) * sampleRate)));
  }
  double local(double t) const {
    auto s = static_cast<double>(sampleAt(t)) - static_cast<double>(cutStart);
    return std::clamp(s, 0.0, static_cast<double>(cutEnd - cutStart)) / sampleRate;
  }
};

Trim trimEdgePauses(const FestivalPhrase& fp, size_t samples, int sampleRate) {
  Trim t;
  t.sampleRate = sampleRate;
  t.total = samples;
  t.first = 0;
  t.last = fp.segments.size();
  while (t.first < fp.segments.size() && fp.segments[t.first].symbol == "pau") ++t.first;
  while (t.last > t.first && fp.segments[t.last - 1].symbol == "pau") --t.last;
  t.cutStart = t.sampleAt(fp.segments[t.first].start);
  t.cutEnd = t.sampleAt(fp.segments[t.last - 1].end);
  return t;
}

// One word on the timeline: its syllables with their phonemes and nuclei, its accent's peak.
Word timelineWord(const language::Word& planned, const std::vector<int>& syllables, const FestivalPhrase& fp,
                  const PhraseContour& pc, const Contour& contour, const Trim& trim, int accentContourSyllable) {
  Word word = timelineWord(planned);
  word.stressedSyllable = accentedSyllable(syllables, fp);
  for (int k : syllables) {
    const FestivalSyllable& fs = fp.syllables[static_cast<size_t>(k)];
    Syllable syl;
    syl.stressed = fs.stressed;
    for (int si : fs.segments) {
      const FestivalSegment& s = fp.segments[static_cast<size_t>(si)];
      syl.phonemes.push_back({s.symbol, trim.local(s.start), trim.local(s.end)});
    }
    syl.start = syl.phonemes.front().start;
    syl.end = syl.phonemes.back().end;
    // The nucleus: its vowel, or the voiced stretch when the syllable has none.
    const ContourSyllable& c = pc.phrase.syllables[static_cast<size_t>(pc.contourIndex[static_cast<size_t>(k)])];
    syl.vowelStart = trim.local(c.voicedStart);
    syl.vowelEnd = trim.local(c.voicedEnd);
    for (int si : fs.segments)
      if (fp.segments[static_cast<size_t>(si)].vowel) {
        syl.vowelStart = trim.local(fp.segments[static_cast<size_t>(si)].start);
        syl.vowelEnd = trim.local(fp.segments[static_cast<size_t>(si)].end);
        break;
      }
    word.syllables.push_back(std::move(syl));
  }
  word.start = word.syllables.front().start;
  word.end = word.syllables.back().end;
  if (word.accent)
    if (auto t = contour.starredTimes[static_cast<size_t>(accentContourSyllable)]) word.accentPeak = trim.local(*t);
  return word;
}

}  // namespace

SpokenPhrase speakPhrase(FestivalEngine& festival, const language::IntonationalPhrase& ip,
                         const PitchRange& range, const BoundaryHeights& heights, double durationStretch,
                         int sampleRate, const std::string& turn) {
  const FestivalPhrase fp = analysePhrase(festival, ip, durationStretch, turn);
  const std::vector<std::vector<int>> syllables = wordSyllables(fp, ip, turn);
  const PhraseContour pc = phraseContour(fp, ip, syllables);
  Contour contour;
  try {
    contour = tobiContour(pc.phrase, range, heights);
  } catch (const Error& e) {
    throw InputError(turn + ": " + e.message());
  }
  SynthesizedAudio audio = festival.speak(contour.targets);
  std::vector<int16_t> samples = resample(audio.samples, audio.sampleRate, sampleRate);
  const Trim trim = trimEdgePauses(fp, samples.size(), sampleRate);

  SpokenPhrase out;
  out.samples.assign(samples.begin() + static_cast<std::ptrdiff_t>(trim.cutStart),
                     samples.begin() + static_cast<std::ptrdiff_t>(trim.cutEnd));
  for (size_t i = trim.first; i < trim.last; ++i) {
    const FestivalSegment& s = fp.segments[i];
    out.phonemes.push_back({s.symbol, trim.local(s.start), trim.local(s.end)});
    if (s.symbol == "pau") out.pauses.push_back({trim.local(s.start), trim.local(s.end), -1, "phrase"});
  }
  Phrase& phrase = out.phrase;
  phrase.boundary = ip.boundary;
  phrase.nucleus = ip.nucleus;
  if (phrase.nucleus < 0)  // the nuclear stress is the phrase's last accent
    for (size_t w = 0; w < ip.words.size(); ++w)
      if (ip.words[w].accent) phrase.nucleus = static_cast<int>(w);
  for (size_t w = 0; w < ip.words.size(); ++w)
    phrase.words.push_back(
        timelineWord(ip.words[w], syllables[w], fp, pc, contour, trim, pc.contourSyllable(syllables, w)));
  phrase.start = phrase.words.front().start;
  phrase.end = phrase.words.back().end;
  if (phrase.nucleus >= 0 && phrase.nucleus < static_cast<int>(phrase.words.size())) {
    const Word& n = phrase.words[static_cast<size_t>(phrase.nucleus)];
    phrase.nuclearStress = n.syllables[static_cast<size_t>(pc.accentSyl[static_cast<size_t>(phrase.nucleus)])].vowelStart;
  }
  return out;
}

}  // namespace animconv::speech
