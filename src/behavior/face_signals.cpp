#include "behavior/face_signals.h"

#include <algorithm>

#include "core/rng.h"

namespace animconv::behavior {

namespace {

constexpr double kBlinkSeconds = 0.22;   // a full blink
constexpr double kMinBlink = 0.10;        // the quickest blink: fits a speaker's 0.1 s phrase pause
constexpr double kWetted = 1.0;          // no manipulator blink this close to another blink

FacialAction browRaise(const std::string& au, double start, double end, std::optional<double> peak,
                       double amount, std::string reason) {
  FacialAction a;
  a.au = au;
  a.group = "conversational-signal";
  a.start = start;
  a.end = std::max(end, start + 0.1);
  const double d = a.end - a.start;
  a.attackPeak = peak && *peak > a.start && *peak < a.end ? *peak : a.start + 0.3 * d;
  a.relax = std::max(a.attackPeak, a.end - 0.25 * d);
  a.amount = amount;
  a.reason = std::move(reason);
  return a;
}

void addBrowRaise(std::vector<FacialAction>& out, const speech::Word& w, double amount, const std::string& reason) {
  for (const char* au : {kInnerBrowRaiser, kOuterBrowRaiser}) out.push_back(browRaise(au, w.start, w.end, w.accentPeak, amount, reason));
}

// The silence after phrase p of a turn: the phrase pause, the turn pause, or the nominal
// blink after the last turn.
std::pair<double, double> pauseAfter(const speech::Timeline& t, const speech::Turn& turn, size_t p) {
  const double end = turn.phrases[p].end;
  for (const auto& pause : t.pauses)
    if (pause.start >= end - 0.02 && pause.start <= end + 0.05) return {pause.start, pause.end};
  return {end, std::max(end + kBlinkSeconds, t.duration)};
}

bool endsSentence(const speech::Turn& turn, size_t p) {
  const std::string& b = turn.phrases[p].boundary;
  return p + 1 == turn.phrases.size() || b == "L-L%" || b == "H-H%";
}

}  // namespace

FacialAction facialSpan(const std::string& au, std::string group, double start, double end, double minSeconds,
                        double attackShare, double relaxShare, double amount, std::string reason) {
  FacialAction a;
  a.au = au;
  a.group = std::move(group);
  a.start = start;
  a.end = std::max(end, start + minSeconds);
  a.attackPeak = start + attackShare * (a.end - start);
  a.relax = start + relaxShare * (a.end - start);
  a.amount = amount;
  a.reason = std::move(reason);
  return a;
}

FacialAction blinkAt(double start, double end, std::string group, std::string reason) {
  FacialAction a;
  a.au = kBlink;
  a.group = std::move(group);
  a.start = start;
  a.end = start + std::clamp(end - start, kMinBlink, kBlinkSeconds);
  const double d = a.end - a.start;
  a.attackPeak = start + 0.35 * d;       // closing is quicker than opening
  a.relax = start + 0.5 * d;
  a.amount = 1;
  a.reason = std::move(reason);
  return a;
}

std::vector<FacialAction> conversationalSignals(const speech::Timeline& t, const scene::Agent& agent,
                                                uint64_t seed) {
  std::vector<FacialAction> out;
  Rng rng(seed, "face/conversational-signal/" + agent.name);
  const double p = agent.personality.get("browRaiseOnAccent");
  for (const auto& turn : t.turns) {
    if (turn.speaker != agent.name) continue;
    for (size_t ph = 0; ph < turn.phrases.size(); ++ph) {
      const auto& phrase = turn.phrases[ph];
      const bool questionEnd = phrase.boundary == "H-H%" && ph + 1 == turn.phrases.size();
      for (size_t wi = 0; wi < phrase.words.size(); ++wi) {
        const auto& w = phrase.words[wi];
        const bool last = wi + 1 == phrase.words.size();
        if (questionEnd && last) {
          addBrowRaise(out, w, 1.0, "end of question '" + w.text + "'");
          if (w.accent) rng.uniform();   // the accent's draw is still made: streams stay aligned
          continue;
        }
        if (w.accent && rng.bernoulli(p)) addBrowRaise(out, w, 0.8, "accent " + *w.accent + " on '" + w.text + "'");
      }
    }
  }
  return out;
}

std::vector<FacialAction> punctuators(const speech::Timeline& t, const scene::Agent& agent, uint64_t seed) {
  std::vector<FacialAction> out;
  Rng rng(seed, "face/punctuator/" + agent.name);
  const double frown = agent.personality.get("frownOnPause");
  for (const auto& turn : t.turns) {
    if (turn.speaker != agent.name) continue;
    for (size_t p = 0; p < turn.phrases.size(); ++p) {
      auto [start, end] = pauseAfter(t, turn, p);
      const std::string after = "'" + turn.phrases[p].words.back().text + "' (turn " + std::to_string(turn.index) + ")";
      if (endsSentence(turn, p)) {
        out.push_back(blinkAt(start, end, "punctuator", "pause after " + turn.phrases[p].boundary + " " + after));
      } else if (rng.bernoulli(frown)) {
        out.push_back(facialSpan(kBrowLowerer, "punctuator", start, end, 0.15, 0.3, 0.7, 0.5,
                                 "continuation pause after " + after));
      }
    }
  }
  return out;
}

std::vector<FacialAction> manipulators(const speech::Timeline& t, const scene::Agent& agent,
                                       const std::vector<FacialAction>& punctuatorBlinks, uint64_t seed) {
  std::vector<FacialAction> out;
  const double rate = agent.personality.get("blinkRate");
  if (rate <= 0) return out;
  Rng rng(seed, "face/manipulator/" + agent.name);
  const double mean = 60.0 / rate;
  for (double clock = mean * rng.uniform(0.2, 1.0); clock + kBlinkSeconds < t.duration;
       clock += mean * rng.uniform(0.6, 1.4)) {
    bool wetted = false;
    for (const auto& b : punctuatorBlinks)
      wetted |= b.au == kBlink && std::abs(b.start - clock) < kWetted;
    if (!wetted) out.push_back(blinkAt(clock, clock + kBlinkSeconds, "manipulator", "wetting the eyes"));
  }
  return out;
}

std::vector<FacialAction> facialExpression(const scene::Scene& scene, const speech::Timeline& t,
                                           const scene::Agent& agent) {
  std::vector<FacialAction> out = conversationalSignals(t, agent, scene.seed);
  std::vector<FacialAction> punct = punctuators(t, agent, scene.seed);
  std::vector<FacialAction> manip = manipulators(t, agent, punct, scene.seed);
  std::vector<FacialAction> emb = emblems(scene, t, agent);
  for (auto* v : {&punct, &manip, &emb}) out.insert(out.end(), v->begin(), v->end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
  return out;
}

}  // namespace animconv::behavior
