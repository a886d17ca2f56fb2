#include "render/shading.h"

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

namespace animconv::render {

Material materialForPart(const std::string& part, glm::vec3 color) {
  struct Highlight {
    float specular, shininess;
  };
  // Skin and cloth get broad, faint highlights; varnish and shoes a tighter sheen; the eyes a
  // strong narrow one, which reads as the highlight that makes a face look alive.
  static const std::map<std::string, Highlight> table = {
      {"skin", {0.05f, 14.0f}},      {"lips", {0.10f, 28.0f}},   {"hair", {0.04f, 10.0f}},
      {"brows", {0.02f, 8.0f}},      {"shirt", {0.02f, 6.0f}},   {"trousers", {0.02f, 6.0f}},
      {"shoes", {0.12f, 40.0f}},     {"eye-white", {0.5f, 150.0f}}, {"iris", {0.9f, 120.0f}},
      {"counter", {0.08f, 40.0f}},   {"floor", {0.04f, 14.0f}},  {"wall", {0.01f, 4.0f}},
      {"check", {0.02f, 8.0f}},      {"box", {0.03f, 10.0f}},    {"panel", {0.03f, 10.0f}},
      {"baseboard", {0.05f, 20.0f}},
  };
  Material m;
  m.name = part;
  m.albedo = glm::clamp(color, glm::vec3(0.0f), glm::vec3(1.0f));
  if (auto it = table.find(part); it != table.end()) {
    m.specular = it->second.specular;
    m.shininess = it->second.shininess;
  }
  m.checkPattern = part == "check" ? 1.0f : 0.0f;
  return m;
}

float checkPrint(glm::vec3 uvw) {
  if (uvw.y < 0.5f) return 1.0f;  // only the top face is printed
  const float x = uvw.x, z = uvw.z;
  auto line = [&](float zc, float x0, float x1) {
    return z > zc - 0.025f && z < zc + 0.025f && x > x0 && x < x1;
  };
  const bool ink = line(0.30f, 0.08f, 0.62f) || line(0.55f, 0.08f, 0.80f) || line(0.80f, 0.55f, 0.92f) ||
                   (x > 0.70f && x < 0.92f && z > 0.22f && z < 0.42f);
  return ink ? 0.45f : 1.0f;
}

glm::vec3 background(glm::vec3 dir) {
  const float t = std::clamp(0.5f + 0.5f * dir.y, 0.0f, 1.0f);
  return glm::mix(glm::vec3(0.02f, 0.02f, 0.025f), glm::vec3(0.08f, 0.09f, 0.11f), t);
}

namespace {

// The linear value at which each 8-bit code begins: the inverse of the shoulder and of the
// sRGB curve at the midpoints between codes, so encoding is a search, not a pow per channel.
struct SrgbThresholds {
  std::array<float, 255> start{};
  SrgbThresholds() {
    for (int k = 1; k <= 255; ++k) {
      const double s = (k - 0.5) / 255.0;
      const double l = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
      const double x = l <= 0.8 ? l : 0.8 - 0.2 * std::log(1.0 - (l - 0.8) / 0.2);
      start[static_cast<size_t>(k - 1)] = static_cast<float>(x);
    }
    bucket.resize(static_cast<size_t>(start.back() * kBucketsPerUnit) + 1);
    unsigned code = 0;
    for (size_t b = 0; b < bucket.size(); ++b) {
      const float x = static_cast<float>(b) / kBucketsPerUnit;
      while (code < 255 && x >= start[code]) ++code;
      bucket[b] = static_cast<uint8_t>(code);
    }
  }
  static constexpr float kBucketsPerUnit = 4096.0f;
  std::vector<uint8_t> bucket;  // the code at the start of each 1/4096 of linear range
};

const SrgbThresholds kSrgb;

}  // namespace

namespace {

inline uint8_t encodeWith(const SrgbThresholds& table, float x) {
  if (!(x > 0.0f)) return 0;
  if (x >= table.start.back()) return 255;
  // The coarse table gives the code at the start of x's bucket; a step or two finds x's own.
  unsigned code = table.bucket[static_cast<size_t>(x * SrgbThresholds::kBucketsPerUnit)];
  while (x >= table.start[code]) ++code;
  return static_cast<uint8_t>(code);
}

}  // namespace

uint8_t encodeSrgb8(float x) { return encodeWith(kSrgb, x); }

void encodeSrgb8(const float* linear, uint8_t* out, size_t n) {
  const SrgbThresholds& table = kSrgb;
  for (size_t i = 0; i < n; ++i) out[i] = encodeWith(table, linear[i]);
}

}  // namespace animconv::render
