#include <catch2/catch.hpp>

#include "core/time.h"

using namespace animconv;

TEST_CASE("frames sample the clock at i / fps") {
  REQUIRE(frameTime(30, 30) == Approx(1.0));
  REQUIRE(frameAt(1.0, 30) == 30);
  REQUIRE(frameAt(0.999, 30) == 29);
  REQUIRE(frameAt(frameTime(7, 29.97), 29.97) == 7);  // no off-by-one from rounding
}

TEST_CASE("a clip's frame count covers its duration") {
  REQUIRE(frameCount(1.0, 30) == 30);
  REQUIRE(frameCount(1.01, 30) == 31);
  REQUIRE(frameCount(0, 30) == 0);
}
