#include "behavior/lips.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/time.h"

namespace animconv::behavior {

namespace {

// Temporal constraints of pass 2, in seconds: how far a neighbour's shape reaches.
constexpr double kAnticipation = 0.15;   // toward a coming shape (anticipatory coarticulation)
constexpr double kCarryOver = 0.08;      // from a past shape (carry-over coarticulation)
constexpr double kWindow = 0.30;         // no influence beyond this
constexpr int kReach = 2;                // phonemes on each side
constexpr double kSilenceGap = 0.03;     // a gap longer than this between phonemes is rest

VisemeWeights oneHot(const std::string& viseme) {
  VisemeWeights w{};
  w[visemeIndex(viseme)] = 1;
  return w;
}

const int kRest = 8;  // index of X

}  // namespace

int visemeIndex(const std::string& viseme) {
  for (size_t i = 0; i < kVisemes.size(); ++i)
    if (kVisemes[i] == viseme) return static_cast<int>(i);
  throw Error("unknown viseme '" + viseme + "'");
}

std::vector<speech::Phoneme> agentPhonemes(const speech::Timeline& t, const std::string& agent) {
  std::vector<speech::Phoneme> out;
  double clock = 0;
  auto rest = [&](double until) {
    if (until - clock > kSilenceGap) out.push_back({"pau", clock, until});
    clock = std::max(clock, until);
  };
  for (const auto& turn : t.turns) {
    if (turn.speaker != agent) continue;
    for (const auto& ref : speech::phonemesOf(turn)) {
      rest(ref.phoneme->start);
      out.push_back(*ref.phoneme);
      clock = std::max(clock, ref.phoneme->end);
    }
  }
  rest(std::max(t.duration, clock));
  return out;
}

// Pass 1 (§4.9): "phonemes are associated to some characteristic shapes with different
// degree of deformability".
std::vector<LipTarget> characteristicShapes(const std::vector<speech::Phoneme>& phonemes,
                                            const VisemeTable& table) {
  std::vector<LipTarget> out;
  for (const auto& p : phonemes) {
    const PhonemeShape& shape = table.shapeOf(p.symbol);
    LipTarget t;
    t.phoneme = p.symbol;
    t.start = p.start;
    t.end = p.end;
    t.time = 0.5 * (p.start + p.end);
    t.weights = oneHot(shape.viseme);
    t.deformability = shape.deformability;
    t.closure = shape.viseme == "A";
    out.push_back(t);
  }
  return out;
}

// Pass 2 (§4.9): "for deformable elements, temporal and spatial constraints modify these
// shapes to consider their surrounding context". Uses the pass-1 shapes of the neighbours,
// so the result does not depend on the order of the scan.
void coarticulate(std::vector<LipTarget>& targets, const VisemeTable& table) {
  const std::vector<LipTarget> own = targets;
  const int n = static_cast<int>(own.size());
  for (int i = 0; i < n; ++i) {
    const LipTarget& me = own[i];
    if (me.deformability <= 0 || me.phoneme == "pau") continue;
    const double maxOpen = table.shapeOf(me.phoneme).maxOpen;
    VisemeWeights influence{};
    double total = 0;
    for (int j = std::max(0, i - kReach); j <= std::min(n - 1, i + kReach); ++j) {
      if (j == i) continue;
      const LipTarget& other = own[j];
      if (other.weights[kRest] > 0.5) continue;               // silence shapes nothing
      if (other.deformability >= me.deformability) continue;  // only dominant shapes spread
      // Stop at silence between the two: coarticulation does not cross a pause.
      bool blocked = false;
      for (int k = std::min(i, j) + 1; k < std::max(i, j); ++k) blocked |= own[k].weights[kRest] > 0.5;
      if (blocked) continue;
      const double gap = std::abs(other.time - me.time);
      if (gap > kWindow) continue;
      const double temporal = std::exp(-gap / (j > i ? kAnticipation : kCarryOver));
      const std::string& v = kVisemes[std::max_element(other.weights.begin(), other.weights.end()) -
                                      other.weights.begin()];
      const VisemeInfo& info = table.viseme(v);
      const double spatial = info.rounded ? 1.0 : std::min(1.0, maxOpen / std::max(info.openness, 1e-6));
      const double a = temporal * spatial;
      for (size_t k = 0; k < influence.size(); ++k) influence[k] += a * other.weights[k];
      total += a;
    }
    if (total <= 0) continue;
    const double scale = me.deformability / std::max(1.0, total);
    for (size_t k = 0; k < influence.size(); ++k)
      targets[i].weights[k] = me.weights[k] * (1 - scale * total) + scale * influence[k];
  }
}

// Pass 3: interpolate between the targets at every frame, smooth over three frames, then
// make sure every bilabial closes the lips at the frame nearest its centre.
std::vector<LipKey> sampleAtFrameRate(const std::vector<LipTarget>& targets, double fps, double duration) {
  const int64_t frames = std::max<int64_t>(1, frameCount(duration, fps));
  std::vector<VisemeWeights> w(frames, oneHot("X"));
  size_t k = 0;
  for (int64_t f = 0; f < frames; ++f) {
    const double t = frameTime(f, fps);
    while (k + 1 < targets.size() && targets[k + 1].time <= t) ++k;
    if (targets.empty()) break;
    if (t <= targets.front().time) { w[f] = targets.front().weights; continue; }
    if (k + 1 >= targets.size()) { w[f] = targets.back().weights; continue; }
    const LipTarget& a = targets[k];
    const LipTarget& b = targets[k + 1];
    double u = (t - a.time) / std::max(1e-9, b.time - a.time);
    u = u * u * (3 - 2 * u);  // ease in and out between shapes
    for (size_t v = 0; v < w[f].size(); ++v) w[f][v] = (1 - u) * a.weights[v] + u * b.weights[v];
  }
  std::vector<VisemeWeights> s = w;
  for (int64_t f = 1; f + 1 < frames; ++f)
    for (size_t v = 0; v < s[f].size(); ++v) s[f][v] = 0.25 * w[f - 1][v] + 0.5 * w[f][v] + 0.25 * w[f + 1][v];
  const VisemeWeights closed = oneHot("A");
  for (const auto& t : targets) {
    if (!t.closure) continue;
    for (int64_t f = std::max<int64_t>(0, frameAt(t.start, fps)); f < frames && frameTime(f, fps) < t.end; ++f)
      if (frameTime(f, fps) >= t.start)
        for (size_t v = 0; v < s[f].size(); ++v) s[f][v] = 0.15 * s[f][v] + 0.85 * closed[v];
    const int64_t centre = std::clamp<int64_t>(std::llround(t.time * fps), 0, frames - 1);
    s[centre] = closed;
  }
  std::vector<LipKey> keys;
  keys.reserve(frames);
  for (int64_t f = 0; f < frames; ++f) {
    LipKey key;
    key.time = frameTime(f, fps);
    key.viseme = kVisemes[std::max_element(s[f].begin(), s[f].end()) - s[f].begin()];
    for (size_t v = 0; v < s[f].size(); ++v)
      if (s[f][v] >= 0.005) key.weights.emplace_back(kVisemes[v], std::round(s[f][v] * 1e4) / 1e4);
    keys.push_back(std::move(key));
  }
  return keys;
}

std::vector<LipKey> lipShapes(const speech::Timeline& t, const std::string& agent,
                              const VisemeTable& visemes, double fps) {
  // The agent's phonemes are of its voice's phone set, the same in every turn it speaks.
  std::string phoneSet = "radio";
  for (const auto& turn : t.turns)
    if (turn.speaker == agent) phoneSet = turn.phoneSet;
  const VisemeTable table = visemes.forPhoneSet(phoneSet);
  std::vector<LipTarget> targets = characteristicShapes(agentPhonemes(t, agent), table);
  coarticulate(targets, table);
  return sampleAtFrameRate(targets, fps, t.duration);
}

}  // namespace animconv::behavior
