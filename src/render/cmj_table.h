#pragma once
// Kensler's correlated multi-jittered patterns (render/sampler.h) of one sample count, drawn
// once and looked up per sample. Drawing a pattern costs three cycle-walking permutations
// and two hashes per sample, which made sampling a quarter of a frame when it ran for every
// sample of every pixel; a lookup costs a load. A pixel's pattern key picks one of
// kPatterns tabulated patterns and one of its four mirror images: mirroring keeps each
// sample in its strata, so every pixel's samples stay stratified in 2D and in each axis.
#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>

namespace animconv::render {

class CmjTable {
 public:
  static constexpr uint32_t kPatterns = 1024;

  // The table of n samples per pattern, made on first use and shared by every frame.
  static std::shared_ptr<const CmjTable> of(uint32_t n);

  uint32_t count() const { return n_; }

  // Sample s of pattern key p in the unit square.
  glm::vec2 square(uint32_t s, uint32_t p) const {
    const glm::vec2 u = square_[index(s, p)];
    return {pick(p & kMirrorX, 1.0f - u.x, u.x), pick(p & kMirrorY, 1.0f - u.y, u.y)};
  }

  // The same sample carried to the unit disc, area-preserving (r = sqrt(u.x), phi = 2 pi u.y),
  // as lights' discs and cosine-weighted hemispheres need it.
  glm::vec2 disc(uint32_t s, uint32_t p) const {
    const glm::vec2 d = disc_[index(s, p)];
    // A mirror bit, moved to the sign bit, negates the coordinate.
    return {flipSign(d.x, p & kMirrorX), flipSign(d.y, (p & kMirrorY) << 1)};
  }

  explicit CmjTable(uint32_t n);

 private:
  static constexpr uint32_t kMirrorX = 1u << 31, kMirrorY = 1u << 30;
  // The mirror bits are random per pixel, so a branch on them would be mispredicted half the
  // time: they choose by masks instead.
  static float flipSign(float x, uint32_t signBit) { return std::bit_cast<float>(std::bit_cast<uint32_t>(x) ^ signBit); }
  static float pick(uint32_t bit, float yes, float no) {
    const uint32_t mask = 0u - static_cast<uint32_t>(bit != 0);
    return std::bit_cast<float>((std::bit_cast<uint32_t>(yes) & mask) | (std::bit_cast<uint32_t>(no) & ~mask));
  }
  size_t index(uint32_t s, uint32_t p) const { return static_cast<size_t>(p & (kPatterns - 1)) * n_ + s; }

  uint32_t n_;
  std::vector<glm::vec2> square_, disc_;
};

}  // namespace animconv::render
