#pragma once
// Seeded random numbers, one stream per named purpose. A stream is derived from the
// scene's seed and its name ("gaze/Gilbert", "render/pixel"), so a new draw in one stage
// never shifts the draws of another. The generator is xoshiro256** seeded by splitmix64;
// its output is defined bit for bit, unlike std:: distributions, so runs repeat on any
// standard library.
#include <cstdint>
#include <string_view>

namespace animconv {

uint64_t hashName(std::string_view name);           // FNV-1a, 64 bit
uint64_t mixSeed(uint64_t a, uint64_t b);           // splitmix64 of a combination

class Rng {
 public:
  Rng(uint64_t seed, std::string_view purpose);
  explicit Rng(uint64_t state);                     // from an already mixed state

  uint64_t next();                                  // 64 uniform bits
  double uniform();                                 // [0, 1), 53 bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool bernoulli(double p) { return uniform() < p; }
  int uniformInt(int lo, int hi);                   // inclusive both ends

 private:
  uint64_t s_[4];
};

}  // namespace animconv
