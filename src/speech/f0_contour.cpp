#include "speech/f0_contour.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "language/utterances.h"

namespace animconv::speech {

namespace {

// Where a tone's target is: a time and a height in percent of the range.
struct Tone {
  double time = 0;
  double level = 0;
  bool starred = false;
  int syllable = -1;
};

// Declination (Pierrehumbert 1980; Liberman & Pierrehumbert 1984): the baseline and the
// topline fall over the phrase, so a later tone of the same label is lower. A fixed rate per
// second, capped, so that long phrases do not sink below the voice's range.
constexpr double kDeclinationPerSecond = 0.05;
constexpr double kMaxDeclination = 0.15;

// Jilka, Möhler & Dogil place a leading or trailing tone 0.2 s from its starred tone.
constexpr double kLeadingToneOffset = 0.2;
// Two targets closer than this are merged into the later one (the rules' overlap problems).
constexpr double kMinTargetSpacing = 0.03;

// The speaker's range derived from a voice's F0 statistics: the baseline 1.5 standard deviations
// below its mean, the topline four deviations above the baseline, scaled by pitchRange.
constexpr double kBaselineDeviations = 1.5;
constexpr double kRangeDeviations = 4.0;

// Heights in percent of the range, after Jilka, Möhler & Dogil's tables.
constexpr double kHigh = 100, kLow = 0;
constexpr double kDownstepped = 70;          // !H*: their Downstep_Factor 0.70
constexpr double kLeadingLow = 20;           // the L of L+H*
// nuclearProminence: the nuclear accent is the phrase's most prominent, its H above the other
// accents' and, when a high boundary follows it, above the final rise.
constexpr double kNuclearHigh = 115;
constexpr double kNuclearAboveHighBoundary = 150;
// valleys: between two high targets more than kValleyGap apart F0 sags to kValleyDip (JMD's
// Valley_Dip, Pierrehumbert's sagging transition between H tones): one valley halfway when they
// are less than 2 x kValleyGap apart, else one kValleyGap after the first and one before the second.
constexpr double kValleyDip = 75;
constexpr double kValleyGap = 0.25;
// phraseOnset: an unaccented phrase start sits in the lower middle of the range (JMD's start-tone
// rule starts at 50 and moves toward the next accent's first tone).
constexpr double kOnsetLevel = 40;
constexpr double kOnsetTowardHigh = 50, kOnsetTowardLow = 25;

double declination(const ContourPhrase& phrase, double t) {
  return 1.0 - std::min(kMaxDeclination, kDeclinationPerSecond * std::max(0.0, t - phrase.start));
}

double levelHz(const ContourPhrase& phrase, const PitchRange& range, const Tone& tone) {
  double hz = range.baseline + tone.level / 100.0 * (range.topline - range.baseline);
  return std::max(40.0, hz * declination(phrase, tone.time));
}

double voicedPoint(const ContourSyllable& s, double percent) {
  return s.voicedStart + (s.voicedEnd - s.voicedStart) * percent / 100.0;
}

bool startsLow(const std::string& accent) { return accent.front() == 'L'; }

// The percentage of the accented syllable's voicing where the starred tone sits (JMD): late in
// a phrase-initial syllable, early in a phrase-final one so the boundary has room to move.
double starredPosition(const ContourPhrase& phrase, size_t syl, double initial, double medial) {
  bool first = syl == 0, last = syl + 1 == phrase.syllables.size();
  if (last) return first ? 50 : 25;
  return first ? initial : medial;
}

// Pitch accents (Pierrehumbert's inventory as used by ToBI).
void accentTones(const ContourPhrase& phrase, size_t syl, std::vector<Tone>& tones) {
  const ContourSyllable& s = phrase.syllables[syl];
  const std::string& a = *s.accent;
  int i = static_cast<int>(syl);
  auto star = [&](double initial, double medial, double level) {
    Tone t{voicedPoint(s, starredPosition(phrase, syl, initial, medial)), level, true, i};
    return t;
  };
  if (a == "H*") {
    tones.push_back(star(85, 60, kHigh));
  } else if (a == "!H*") {
    tones.push_back(star(85, 60, kDownstepped));
  } else if (a == "L*") {
    tones.push_back(star(85, 60, kLow));
  } else if (a == "L+H*" || a == "L+!H*") {
    Tone h = star(90, 75, a == "L+H*" ? kHigh : kDownstepped);
    tones.push_back({h.time - kLeadingToneOffset, kLeadingLow, false, i});
    tones.push_back(h);
  } else if (a == "L*+H" || a == "L*+!H") {
    Tone l = star(55, 40, kLow);
    tones.push_back(l);
    double trail = std::min(l.time + kLeadingToneOffset, syl + 1 < phrase.syllables.size()
                                                             ? phrase.syllables[syl + 1].voicedEnd
                                                             : s.voicedEnd);
    tones.push_back({trail, a == "L*+H" ? kHigh : kDownstepped, false, i});
  } else if (a == "H+!H*") {
    Tone h = star(90, 60, kDownstepped);
    tones.push_back({h.time - kLeadingToneOffset, kHigh, false, i});
    tones.push_back(h);
  } else {
    throw Error("unknown pitch accent '" + a + "'");
  }
}

// phraseOnset: an unaccented first syllable starts mid-low and, when the first accent is more
// than two syllables away, moves toward that accent's first tone by the end of the syllable.
void phraseOnset(const ContourPhrase& phrase, std::vector<Tone>& tones) {
  const auto& syls = phrase.syllables;
  if (syls.empty() || syls[0].accent) return;
  tones.push_back({syls[0].voicedStart, kOnsetLevel, false, 0});
  for (size_t k = 1; k < syls.size(); ++k)
    if (syls[k].accent) {
      if (k > 2)
        tones.push_back({syls[0].voicedEnd, startsLow(*syls[k].accent) ? kOnsetTowardLow : kOnsetTowardHigh,
                         false, 0});
      return;
    }
}

int lastAccented(const ContourPhrase& phrase) {
  for (int k = static_cast<int>(phrase.syllables.size()) - 1; k >= 0; --k)
    if (phrase.syllables[static_cast<size_t>(k)].accent) return k;
  return -1;
}

// Phrase accent + boundary tone on the phrase's last syllable (JMD's end-tone rules).
void boundaryTones(const ContourPhrase& phrase, const BoundaryHeights& heights, std::vector<Tone>& tones) {
  if (phrase.syllables.empty()) return;
  int last = static_cast<int>(phrase.syllables.size()) - 1;
  const ContourSyllable& s = phrase.syllables.back();
  const std::string& b = phrase.boundary;
  if (b == "H-H%") {
    tones.push_back({voicedPoint(s, 100), heights.high, false, last});
  } else if (b == "L-L%") {
    // The L- phrase accent completes the fall before the L% (placed as L-H%'s L-), so the
    // phrase ends on a low stretch rather than a fall into its last instant.
    bool far = last - lastAccented(phrase) > 2;
    tones.push_back({voicedPoint(s, far ? 0 : 50), kLow, false, last});
    tones.push_back({voicedPoint(s, 100), heights.low, false, last});
  } else if (b == "L-H%") {
    // The L- phrase accent: at the start of the last syllable when the nucleus is far back,
    // halfway through it when the nucleus is close.
    bool far = last - lastAccented(phrase) > 2;
    tones.push_back({voicedPoint(s, far ? 0 : 50), kLow, false, last});
    tones.push_back({voicedPoint(s, 100), heights.continuation, false, last});
  } else if (b == "H-L%") {
    tones.push_back({voicedPoint(s, 100), kHigh, false, last});
  } else {
    throw Error("unknown boundary tone '" + b + "'");
  }
}

// nuclearProminence: the nucleus (the phrase's last accent) has its H above the other accents';
// with a high boundary after a nucleus that is not on the last syllable, above the boundary too.
void nuclearProminence(const ContourPhrase& phrase, const BoundaryHeights& heights, std::vector<Tone>& tones) {
  int nucleus = lastAccented(phrase);
  if (nucleus < 0) return;
  bool highAfter = (phrase.boundary == "H-H%" || phrase.boundary == "H-L%") &&
                   nucleus + 1 < static_cast<int>(phrase.syllables.size());
  for (Tone& t : tones)
    if (t.syllable == nucleus && t.level >= kHigh && t.level < heights.high)
      t.level = highAfter ? kNuclearAboveHighBoundary : kNuclearHigh;
}

// valleys: the sag between two high targets (JMD's valley rule).
void valleys(std::vector<Tone>& tones) {
  std::vector<Tone> added;
  for (size_t k = 0; k + 1 < tones.size(); ++k) {
    const Tone &a = tones[k], &b = tones[k + 1];
    double gap = b.time - a.time;
    if (a.level < kHigh || b.level < kHigh || gap <= kValleyGap) continue;
    if (gap < 2 * kValleyGap) {
      added.push_back({a.time + gap / 2, kValleyDip, false, -1});
    } else {
      added.push_back({a.time + kValleyGap, kValleyDip, false, -1});
      added.push_back({b.time - kValleyGap, kValleyDip, false, -1});
    }
  }
  tones.insert(tones.end(), added.begin(), added.end());
  std::stable_sort(tones.begin(), tones.end(), [](const Tone& x, const Tone& y) { return x.time < y.time; });
}

// onsetPlateau: the unaccented stretch before the first accent stays at the onset's level and
// rises only in the kValleyGap before the accent's first tone (the rise of an H belongs to its
// accented syllable, Pierrehumbert 1980), rather than ramping from the phrase's first syllable.
void onsetPlateau(std::vector<Tone>& tones) {
  if (tones.size() < 2 || tones[0].syllable != 0 || tones[0].starred) return;
  size_t next = 1;
  while (next < tones.size() && tones[next].syllable == 0 && !tones[next].starred) ++next;
  if (next >= tones.size()) return;
  const Tone& last = tones[next - 1];
  double hold = tones[next].time - kValleyGap;
  if (hold - last.time > kMinTargetSpacing)
    tones.insert(tones.begin() + static_cast<std::ptrdiff_t>(next), Tone{hold, last.level, false, -1});
}

// Targets in time order, none before the phrase's first voicing, none closer than
// kMinTargetSpacing to the one before (the later, which belongs to the later tone, wins).
std::vector<Tone> orderTones(std::vector<Tone> tones, double earliest) {
  for (Tone& t : tones) t.time = std::max(t.time, earliest);
  std::stable_sort(tones.begin(), tones.end(), [](const Tone& a, const Tone& b) { return a.time < b.time; });
  std::vector<Tone> out;
  for (const Tone& t : tones) {
    while (!out.empty() && t.time - out.back().time < kMinTargetSpacing && !out.back().starred) out.pop_back();
    if (!out.empty() && t.time - out.back().time < kMinTargetSpacing) {
      if (t.starred) out.back() = t;
      continue;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace

PitchRange voicePitchRange(const VoiceInfo& voice, double pitchRange, double pitch) {
  PitchRange r;
  r.baseline = voice.f0Mean - kBaselineDeviations * voice.f0Std;
  r.topline = r.baseline + kRangeDeviations * voice.f0Std * pitchRange;
  r.baseline *= pitch;
  r.topline *= pitch;
  return r;
}

bool isKnownAccent(const std::string& a) {
  return std::find(language::kPitchAccents.begin(), language::kPitchAccents.end(), a) != language::kPitchAccents.end();
}

bool isKnownBoundary(const std::string& b) {
  return std::find(language::kBoundaryTones.begin(), language::kBoundaryTones.end(), b) != language::kBoundaryTones.end();
}

Contour tobiContour(const ContourPhrase& phrase, const PitchRange& range, const BoundaryHeights& heights) {
  Contour out;
  out.starredTimes.assign(phrase.syllables.size(), std::nullopt);
  if (phrase.syllables.empty()) return out;
  std::vector<Tone> tones;
  phraseOnset(phrase, tones);
  for (size_t k = 0; k < phrase.syllables.size(); ++k)
    if (phrase.syllables[k].accent) accentTones(phrase, k, tones);
  boundaryTones(phrase, heights, tones);
  nuclearProminence(phrase, heights, tones);
  tones = orderTones(std::move(tones), phrase.syllables.front().voicedStart);
  valleys(tones);
  onsetPlateau(tones);

  // The contour is held flat before the first and after the last target, across the
  // utterance's edge pauses, so Festival has F0 defined everywhere.
  out.targets.push_back({phrase.start, levelHz(phrase, range, tones.front())});
  for (const Tone& t : tones) {
    if (t.time > out.targets.back().time) out.targets.push_back({t.time, levelHz(phrase, range, t)});
    if (t.starred) out.starredTimes[static_cast<size_t>(t.syllable)] = t.time;
  }
  if (phrase.end > out.targets.back().time) out.targets.push_back({phrase.end, out.targets.back().f0});
  return out;
}

}  // namespace animconv::speech
