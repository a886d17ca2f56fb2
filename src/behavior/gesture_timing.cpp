#include "behavior/gesture_timing.h"

#include <algorithm>

#include <fmt/format.h>

namespace animconv::behavior {

void addReason(PlannedGesture& g, const std::string& why) {
  g.reason = g.reason.empty() ? why : g.reason + "; " + why;
}

SpeakingWindow speakingWindow(const speech::Timeline& t, size_t turn) {
  SpeakingWindow w;
  w.earliest = t.turns[turn].start;
  w.latest = turn + 1 < t.turns.size() ? t.turns[turn + 1].start : std::max(t.duration, t.turns[turn].end + 1.0);
  return w;
}

void timeStroke(PlannedGesture& g, double vowel, double anticipation) {
  const GesturePrototype& p = *g.call.prototype;
  GesturePhases& ph = g.phases;
  ph.stroke = vowel - anticipation;
  ph.strokeStart = ph.stroke - p.strokePeak * p.strokeDuration;
  ph.strokeEnd = ph.stroke + (1 - p.strokePeak) * p.strokeDuration;
  ph.ready = ph.strokeStart;
}

void timePreparation(PlannedGesture& g, const speech::Phrase& phrase, const SpeakingWindow& w) {
  GesturePhases& ph = g.phases;
  ph.start = std::max(w.earliest, std::min(phrase.start, ph.ready - g.preparationFull));
  // A stroke timed before the turn begins (an accent on the turn's first syllables) has no
  // time to prepare; GestNet aborts it (gest_net.cpp), and its phases still run in order.
  if (ph.ready < ph.start) {
    ph.ready = ph.strokeStart = ph.start;
    ph.stroke = std::max(ph.stroke, ph.start);
    ph.strokeEnd = std::max(ph.strokeEnd, ph.stroke);
  }
}

void timeRelaxation(PlannedGesture& g, const speech::Phrase& phrase, double lastBeatEnd, const SpeakingWindow& w,
                    const GestureLimits& limits) {
  GesturePhases& ph = g.phases;
  ph.relax = std::max({ph.strokeEnd, lastBeatEnd, phrase.end - g.relaxationFull});
  ph.end = ph.relax + g.relaxationFull;
  if (ph.end <= w.latest) return;
  // The hands must be at rest before the next speaker begins.
  ph.end = w.latest;
  if (ph.end - ph.relax >= limits.minRelaxation) {
    g.foreshortened = true;
    addReason(g, fmt::format("relaxation shortened to {:.2f} s of {:.2f} s: the hands rest before the next turn at {:.2f} s",
                             ph.end - ph.relax, g.relaxationFull, w.latest));
    return;
  }
  ph.relax = ph.end - limits.minRelaxation;
  if (ph.strokeEnd > ph.relax) {
    const double kept = ph.relax - ph.strokeStart;
    ph.strokeEnd = ph.relax;
    if (kept < limits.minStroke || ph.stroke > ph.strokeEnd) {
      g.aborted = true;
      addReason(g, fmt::format("aborted: {:.2f} s left for the stroke before the next turn at {:.2f} s", std::max(0.0, kept),
                               w.latest));
      return;
    }
    g.foreshortened = true;
    addReason(g, fmt::format("stroke cut to {:.2f} s so the hands rest before the next turn at {:.2f} s", kept, w.latest));
  }
}

void timeBeat(PlannedGesture& g, double stressedVowel, const SpeakingWindow& w, const GestureLimits& limits) {
  const GesturePrototype& p = *g.call.prototype;
  GesturePhases& ph = g.phases;
  ph.stroke = stressedVowel;  // beats fall on the stressed syllable (§4.2)
  ph.strokeStart = ph.stroke - p.strokePeak * p.strokeDuration;
  ph.strokeEnd = ph.stroke + (1 - p.strokePeak) * p.strokeDuration;
  ph.ready = ph.strokeStart;
  ph.start = std::max(w.earliest, ph.ready - g.preparationFull);
  ph.relax = ph.strokeEnd;
  ph.end = std::min(w.latest, ph.relax + g.relaxationFull);
  if (ph.ready - ph.start < g.preparationFull - 1e-9) {
    g.foreshortened = true;
    addReason(g, fmt::format("lift shortened to {:.2f} s: the turn begins at {:.2f} s", ph.ready - ph.start, w.earliest));
  }
  if (ph.end - ph.relax < g.relaxationFull - 1e-9) {
    g.foreshortened = true;
    addReason(g, fmt::format("return shortened to {:.2f} s: the next turn begins at {:.2f} s", ph.end - ph.relax, w.latest));
  }
  if (ph.ready - ph.start < limits.minPreparation * 0.5 || ph.end - ph.relax < limits.minRelaxation * 0.5 ||
      ph.strokeStart < w.earliest || ph.strokeEnd > w.latest) {
    g.aborted = true;
    addReason(g, "aborted: too little time inside the turn for a beat");
  }
}

void chainBeats(std::vector<PlannedGesture*>& beats) {
  for (size_t i = 0; i + 1 < beats.size(); ++i) {
    PlannedGesture& a = *beats[i];
    PlannedGesture& b = *beats[i + 1];
    if (a.aborted || b.aborted || b.phases.start >= a.phases.end) continue;
    const double meet = std::max(a.phases.strokeEnd, b.phases.start);
    a.phases.relax = a.phases.end = meet;
    b.phases.start = meet;
    a.coarticulated = true;
    addReason(a, fmt::format("goes straight into the beat on '{}'", b.words.front().text));
  }
}

static std::vector<WordRef> wordRefs(const speech::Turn& turn, const GestureCall& c) {
  std::vector<WordRef> out;
  for (int w : c.words) out.push_back(WordRef{turn.index, c.phrase, w, turn.phrases[c.phrase].words[w].text});
  return out;
}

std::vector<PlannedGesture> planGestures(const speech::Turn& turn, const std::vector<GestureCall>& calls,
                                         const GestureDictionary& dictionary, const GestureLimits& limits,
                                         const SpeakingWindow& window) {
  std::vector<PlannedGesture> out;
  for (const GestureCall& c : calls) {
    PlannedGesture g;
    g.call = c;
    g.hands = c.prototype->hands;
    g.trajectory = c.prototype->trajectory;
    g.preparationFull = c.prototype->preparation.value_or(limits.preparation);
    g.relaxationFull = c.prototype->relaxation.value_or(limits.relaxation);
    g.words = wordRefs(turn, c);
    out.push_back(std::move(g));
  }
  // Beats first: a representational gesture's relaxation waits for the phrase's last beat.
  std::vector<PlannedGesture*> beats;
  for (auto& g : out) {
    if (g.call.type != "beat") continue;
    const speech::Phrase& phrase = turn.phrases[g.call.phrase];
    // A beat goes on the lexically stressed syllable, not on the phrase's nucleus.
    const speech::Word& w = phrase.words[g.call.anchorWord];
    double vowel = w.start;
    if (!w.syllables.empty())
      vowel = w.syllables[std::clamp(w.stressedSyllable, 0, static_cast<int>(w.syllables.size()) - 1)].vowelStart;
    timeBeat(g, vowel, window, limits);
    beats.push_back(&g);
  }
  std::sort(beats.begin(), beats.end(), [](auto* a, auto* b) { return a->phases.stroke < b->phases.stroke; });
  chainBeats(beats);
  for (auto& g : out) {
    if (g.call.type == "beat") continue;
    const speech::Phrase& phrase = turn.phrases[g.call.phrase];
    timeStroke(g, anchorVowel(phrase, g.call.anchorWord), dictionary.strokeAnticipation);
    timePreparation(g, phrase, window);
    double lastBeatEnd = g.phases.strokeEnd;
    for (const auto* b : beats)
      if (!b->aborted && b->call.phrase == g.call.phrase && b->phases.stroke > g.phases.stroke)
        lastBeatEnd = std::max(lastBeatEnd, b->phases.strokeEnd);
    timeRelaxation(g, phrase, lastBeatEnd, window, limits);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PlannedGesture& a, const PlannedGesture& b) { return a.phases.start < b.phases.start; });
  return out;
}

}  // namespace animconv::behavior
