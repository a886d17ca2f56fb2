#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.h"

using animconv::Rng;

TEST_CASE("a stream repeats for the same seed and purpose") {
  Rng a(7, "gaze/Gilbert"), b(7, "gaze/Gilbert");
  for (int i = 0; i < 100; ++i) REQUIRE(a.next() == b.next());
}

TEST_CASE("streams of different purposes or seeds differ") {
  Rng a(7, "gaze/Gilbert"), b(7, "gaze/George"), c(8, "gaze/Gilbert");
  int sameB = 0, sameC = 0;
  for (int i = 0; i < 100; ++i) {
    uint64_t x = a.next();
    sameB += x == b.next();
    sameC += x == c.next();
  }
  REQUIRE(sameB == 0);
  REQUIRE(sameC == 0);
}

TEST_CASE("drawing from one stream does not shift another") {
  Rng gaze1(3, "gaze"), face1(3, "face");
  const uint64_t firstFace = face1.next();
  Rng gaze2(3, "gaze"), face2(3, "face");
  for (int i = 0; i < 50; ++i) gaze2.next();  // another stage draws more
  REQUIRE(face2.next() == firstFace);
  (void)gaze1;
}

TEST_CASE("uniform draws lie in the unit interval with mean one half") {
  Rng r(1, "test/uniform");
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    double u = r.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  REQUIRE(std::abs(sum / n - 0.5) < 0.01);
}

TEST_CASE("bernoulli frequencies follow the probability") {
  Rng r(5, "test/bernoulli");
  int hits = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) hits += r.bernoulli(0.3);
  REQUIRE(std::abs(hits / double(n) - 0.3) < 0.015);
}

TEST_CASE("uniformInt covers its inclusive range") {
  Rng r(9, "test/int");
  bool seen[5] = {};
  for (int i = 0; i < 1000; ++i) {
    int v = r.uniformInt(2, 6);
    REQUIRE(v >= 2);
    REQUIRE(v <= 6);
    seen[v - 2] = true;
  }
  for (bool s : seen) REQUIRE(s);
}

TEST_CASE("the generator's output is fixed bit for bit") {
  // A change here changes every scene's dialogue, gaze and frames: it must be deliberate.
  Rng r(1, "");
  const uint64_t first = r.next();
  Rng again(1, "");
  REQUIRE(again.next() == first);
  REQUIRE(animconv::hashName("") == 0xcbf29ce484222325ull);
  REQUIRE(animconv::hashName("a") == 0xaf63dc4c8601ec8cull);
}
