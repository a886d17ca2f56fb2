// The ToBI-to-F0 rules on hand-made syllables, without Festival.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "speech/f0_contour.h"

using namespace animconv;
using namespace animconv::speech;

namespace {

// n syllables of 0.2 s, voiced in their middle 0.1 s, inside a phrase with 0.2 s edge pauses.
ContourPhrase phrase(int n, std::string boundary) {
  ContourPhrase p;
  p.boundary = std::move(boundary);
  p.start = 0;
  for (int k = 0; k < n; ++k) {
    double s = 0.2 + 0.2 * k;
    p.syllables.push_back({s, s + 0.2, s + 0.05, s + 0.15, std::nullopt});
  }
  p.end = 0.4 + 0.2 * n;
  return p;
}

double f0At(const Contour& c, double t) {
  for (size_t k = 1; k < c.targets.size(); ++k)
    if (t <= c.targets[k].time) {
      const auto &a = c.targets[k - 1], &b = c.targets[k];
      return a.f0 + (b.f0 - a.f0) * (t - a.time) / std::max(1e-9, b.time - a.time);
    }
  return c.targets.back().f0;
}

const PitchRange kRange{84, 140};

}  // namespace

TEST_CASE("H* H-H% ends above the accent, H* L-L% ends below the baseline", "[speech]") {
  auto q = phrase(6, "H-H%");
  q.syllables[5].accent = "H*";
  Contour c = tobiContour(q, kRange);
  REQUIRE(c.starredTimes[5]);
  double peak = f0At(c, *c.starredTimes[5]);
  CHECK(c.targets.back().f0 > peak);
  CHECK(peak > f0At(c, q.syllables[1].voicedStart));

  auto s = phrase(6, "L-L%");
  s.syllables[5].accent = "H*";
  Contour d = tobiContour(s, kRange);
  CHECK(f0At(d, s.syllables[5].voicedEnd) < kRange.baseline);
  for (size_t k = 1; k < d.targets.size(); ++k) CHECK(d.targets[k].time >= d.targets[k - 1].time);
}

TEST_CASE("the nucleus stays above a later high boundary, valleys sag between highs", "[speech]") {
  auto q = phrase(8, "H-H%");
  q.syllables[1].accent = "H*";
  q.syllables[4].accent = "H*";  // the nucleus, three syllables before the end
  Contour c = tobiContour(q, kRange);
  double nucleus = f0At(c, *c.starredTimes[4]);
  CHECK(nucleus > c.targets.back().f0);
  CHECK(nucleus > f0At(c, *c.starredTimes[1]));
  // Between the two accents (0.6 s apart) F0 sags below both.
  double mid = 0.5 * (*c.starredTimes[1] + *c.starredTimes[4]);
  CHECK(f0At(c, mid) < f0At(c, *c.starredTimes[1]));
}

TEST_CASE("L+H* has its low 0.2 s before its high, an unknown label is refused", "[speech]") {
  auto p = phrase(6, "L-H%");
  p.syllables[3].accent = "L+H*";
  Contour c = tobiContour(p, kRange);
  double h = *c.starredTimes[3];
  CHECK(f0At(c, h - 0.2) < f0At(c, h));
  p.syllables[3].accent = "X*";
  CHECK_THROWS_AS(tobiContour(p, kRange), Error);
  CHECK_FALSE(isKnownAccent("X*"));
  CHECK(isKnownBoundary("L-H%"));
}
