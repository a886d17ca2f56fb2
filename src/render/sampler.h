#pragma once
// Stratified samples that depend only on (seed, frame, pixel, sample index, dimension):
// Kensler's correlated multi-jittered sampling ("Correlated Multi-Jittered Sampling",
// Pixar tech memo 13-01, 2013). Every pixel's pattern is a hash of its coordinates and the
// frame, so a frame's bytes do not depend on which thread rendered which tile.
#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

#include "core/rng.h"

namespace animconv::render {

// A pseudo-random permutation of [0, l), chosen by p (Kensler §4, a hash by cycle walking).
inline uint32_t cmjPermute(uint32_t i, uint32_t l, uint32_t p) {
  if (l <= 1) return 0;
  uint32_t w = l - 1;
  w |= w >> 1, w |= w >> 2, w |= w >> 4, w |= w >> 8, w |= w >> 16;
  do {
    i ^= p;             i *= 0xe170893du;
    i ^= p >> 16;       i ^= (i & w) >> 4;
    i ^= p >> 8;        i *= 0x0929eb3fu;
    i ^= p >> 23;       i ^= (i & w) >> 1;
    i *= 1u | p >> 27;  i *= 0x6935fa69u;
    i ^= (i & w) >> 11; i *= 0x74dcb303u;
    i ^= (i & w) >> 2;  i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;  i *= 0xc860a3dfu;
    i &= w;             i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}

// A hashed float in [0, 1) (Kensler §4).
inline float cmjRandom(uint32_t i, uint32_t p) {
  i ^= p;             i ^= i >> 17;
  i ^= i >> 10;       i *= 0xb36534e5u;
  i ^= i >> 12;       i ^= i >> 21;
  i *= 0x93fc4795u;   i ^= 0xdf6e307fu;
  i ^= i >> 17;       i *= 1u | p >> 18;
  return static_cast<float>(i) * (1.0f / 4294967808.0f);
}

// Sample s of n in the unit square: stratified in 2D and in each axis (n-rooks).
inline glm::vec2 cmjSample(uint32_t s, uint32_t n, uint32_t p) {
  const auto m = static_cast<uint32_t>(std::sqrt(static_cast<float>(n)));
  const uint32_t rows = (n + m - 1) / m;
  s = cmjPermute(s, n, p * 0x51633e2du);
  const uint32_t sx = cmjPermute(s % m, m, p * 0x68bc21ebu);
  const uint32_t sy = cmjPermute(s / m, rows, p * 0x02e5be93u);
  const float jx = cmjRandom(s, p * 0x967a889bu), jy = cmjRandom(s, p * 0x368cc8b7u);
  return {(static_cast<float>(sx) + (static_cast<float>(sy) + jx) / static_cast<float>(rows)) / static_cast<float>(m),
          (static_cast<float>(s) + jy) / static_cast<float>(n)};
}

// The key of one pixel in one frame, from which its pattern in every sampling dimension
// (film, key light, ambient) follows: computed once per pixel rather than once per dimension.
inline uint64_t pixelKey(uint64_t seed, int64_t frame, int x, int y) {
  const uint64_t pixel = (static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32) | static_cast<uint32_t>(x);
  return mixSeed(mixSeed(seed, static_cast<uint64_t>(frame)), pixel);
}

inline uint32_t pixelPattern(uint64_t key, uint32_t dimension) {
  return static_cast<uint32_t>(mixSeed(key, dimension));
}

// The pattern of one pixel of one frame for one sampling dimension.
inline uint32_t pixelPattern(uint64_t seed, int64_t frame, int x, int y, uint32_t dimension) {
  return pixelPattern(pixelKey(seed, frame, x, y), dimension);
}

}  // namespace animconv::render
