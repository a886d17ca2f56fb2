// The tabulated correlated multi-jittered patterns (render/cmj_table.h): every pattern and
// each of its mirror images is stratified in 2D and in each axis, the disc samples are the
// square's carried by r = sqrt(u), phi = 2 pi v, and the table is the same every time.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>

#include "render/cmj_table.h"

using namespace animconv::render;

namespace {

// Which of n strata along an axis a coordinate in [0, 1] falls in (1.0 belongs to the last).
uint32_t stratum(float u, uint32_t n) { return std::min(n - 1, static_cast<uint32_t>(u * static_cast<float>(n))); }

}  // namespace

TEST_CASE("each tabulated pattern and each of its mirror images keeps Kensler's strata", "[render]") {
  for (const uint32_t n : {1u, 4u, 9u, 16u, 6u}) {
    const auto table = CmjTable::of(n);
    REQUIRE(table->count() == n);
    const auto m = static_cast<uint32_t>(std::sqrt(static_cast<float>(n)));
    const uint32_t rows = (n + m - 1) / m;
    REQUIRE(m * rows == n);  // full grids only, so each cell holds one sample
    for (const uint32_t mirror : {0u, 1u << 30, 1u << 31, 3u << 30})
      for (uint32_t pattern = 0; pattern < CmjTable::kPatterns; pattern += 37) {
        const uint32_t key = mirror | pattern;
        std::set<uint32_t> xs, ys;
        std::set<std::pair<uint32_t, uint32_t>> cells;
        for (uint32_t s = 0; s < n; ++s) {
          const glm::vec2 u = table->square(s, key);
          REQUIRE((u.x >= 0.0f && u.x <= 1.0f && u.y >= 0.0f && u.y <= 1.0f));
          xs.insert(stratum(u.x, n));  // n-rooks: one sample in each column and each row of n
          ys.insert(stratum(u.y, n));
          cells.insert({stratum(u.x, m), stratum(u.y, rows)});  // and one per cell of the m x rows grid
        }
        CHECK(xs.size() == n);
        CHECK(ys.size() == n);
        CHECK(cells.size() == n);
      }
  }
}

TEST_CASE("a tabulated disc sample is its square sample carried to the unit disc", "[render]") {
  const auto table = CmjTable::of(4);
  for (uint32_t key = 0; key < 4000; key += 7)
    for (uint32_t s = 0; s < 4; ++s) {
      const glm::vec2 u = table->square(s, key), d = table->disc(s, key);
      CHECK(std::abs(std::hypot(d.x, d.y) - std::sqrt(u.x)) < 1e-5f);
      // The pattern's own (unmirrored) sample gives the angle; mirrors flip the disc's axes.
      const glm::vec2 u0 = table->square(s, key & (CmjTable::kPatterns - 1));
      const float phi = 6.28318530717959f * u0.y;
      const float ex = std::sqrt(u0.x) * std::cos(phi), ey = std::sqrt(u0.x) * std::sin(phi);
      CHECK(std::abs(std::abs(d.x) - std::abs(ex)) < 1e-5f);
      CHECK(std::abs(std::abs(d.y) - std::abs(ey)) < 1e-5f);
    }
}

TEST_CASE("the tables are shared, not redrawn, and hold distinct patterns", "[render]") {
  const auto a = CmjTable::of(16), b = CmjTable::of(16);
  CHECK(a.get() == b.get());
  // Two keys pick different patterns: the table is not one pattern repeated.
  std::set<std::pair<float, float>> first;
  for (uint32_t pattern = 0; pattern < CmjTable::kPatterns; ++pattern) {
    const glm::vec2 u = a->square(0, pattern);
    first.insert({u.x, u.y});
  }
  CHECK(first.size() == CmjTable::kPatterns);
}
