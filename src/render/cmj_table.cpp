#include "render/cmj_table.h"

#include <cmath>
#include <map>
#include <mutex>

#include "core/rng.h"
#include "render/sampler.h"

namespace animconv::render {

CmjTable::CmjTable(uint32_t n) : n_(n), square_(static_cast<size_t>(kPatterns) * n), disc_(square_.size()) {
  constexpr float kTwoPi = 6.28318530717959f;
  for (uint32_t j = 0; j < kPatterns; ++j) {
    const auto pattern = static_cast<uint32_t>(mixSeed(0x636d6a7461626c65ull, j));
    for (uint32_t s = 0; s < n; ++s) {
      const glm::vec2 u = cmjSample(s, n, pattern);
      const float r = std::sqrt(u.x), phi = kTwoPi * u.y;
      square_[index(s, j)] = u;
      disc_[index(s, j)] = {r * std::cos(phi), r * std::sin(phi)};
    }
  }
}

std::shared_ptr<const CmjTable> CmjTable::of(uint32_t n) {
  static std::mutex mutex;
  static std::map<uint32_t, std::shared_ptr<const CmjTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[n];
  if (!table) table = std::make_shared<const CmjTable>(n);
  return table;
}

}  // namespace animconv::render
