#include "figure/primitives.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace animconv::figure {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// sign(c) |c|^p: the superellipse's parametric power.
float signedPower(float c, float p) { return std::copysign(std::pow(std::fabs(c), p), c); }

glm::vec3 sectionPoint(const Section& s, float angle) {
  const float p = 2.0f / s.exponent;
  return s.centre + s.axisU * (s.radiusU * signedPower(std::cos(angle), p)) +
         s.axisV * (s.radiusV * signedPower(std::sin(angle), p));
}

}  // namespace

MeshPart ringSurface(const std::vector<std::vector<glm::vec3>>& rings, const glm::vec3& startPole,
                     const glm::vec3& endPole, const char* material) {
  MeshPart part;
  part.material = material;
  const auto n = static_cast<uint32_t>(rings.front().size());
  part.positions.push_back(startPole);
  for (const auto& ring : rings) part.positions.insert(part.positions.end(), ring.begin(), ring.end());
  part.positions.push_back(endPole);
  const auto count = static_cast<uint32_t>(rings.size());
  const uint32_t last = static_cast<uint32_t>(part.positions.size()) - 1;
  auto at = [n](uint32_t ring, uint32_t k) { return 1 + ring * n + (k % n); };
  for (uint32_t k = 0; k < n; ++k) part.indices.insert(part.indices.end(), {0, at(0, k + 1), at(0, k)});
  for (uint32_t r = 0; r + 1 < count; ++r)
    for (uint32_t k = 0; k < n; ++k)
      part.indices.insert(part.indices.end(), {at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r, k),
                                               at(r + 1, k + 1), at(r + 1, k)});
  for (uint32_t k = 0; k < n; ++k) part.indices.insert(part.indices.end(), {last, at(count - 1, k), at(count - 1, k + 1)});
  finishClosedSurface(part);
  return part;
}

MeshPart sweep(const std::vector<Section>& sections, const glm::vec3& startPole,
               const glm::vec3& endPole, int segmentsAround, const char* material) {
  std::vector<std::vector<glm::vec3>> rings;
  for (const Section& s : sections) {
    std::vector<glm::vec3> ring;
    for (int k = 0; k < segmentsAround; ++k) ring.push_back(sectionPoint(s, 2.0f * kPi * float(k) / float(segmentsAround)));
    rings.push_back(std::move(ring));
  }
  return ringSurface(rings, startPole, endPole, material);
}

MeshPart loft(const glm::vec3& from, const glm::vec3& to, const glm::vec3& side,
              const std::vector<Station>& stations, float capFraction, int segmentsAround,
              const char* material, int capRings) {
  const glm::vec3 axis = to - from;
  const glm::vec3 dir = glm::normalize(axis);
  const glm::vec3 u = glm::normalize(side - dir * glm::dot(side, dir));
  const glm::vec3 v = glm::cross(dir, u);
  auto make = [&](const Station& st, float along, float scale) {
    Section s;
    s.centre = from + axis * st.t + dir * along + v * st.offsetV;
    s.axisU = u;
    s.axisV = v;
    s.radiusU = st.radiusU * scale;
    s.radiusV = st.radiusV * scale;
    s.exponent = st.exponent;
    return s;
  };
  const int kCapRings = capRings;
  std::vector<Section> sections;
  const Station& first = stations.front();
  const Station& final = stations.back();
  const float capStart = capFraction * std::fmin(first.radiusU, first.radiusV);
  const float capEnd = capFraction * std::fmin(final.radiusU, final.radiusV);
  for (int i = kCapRings; i >= 1; --i) {  // quarter-circle profile into the start pole
    const float phi = 0.5f * kPi * float(i) / float(kCapRings + 1);
    sections.push_back(make(first, -capStart * std::sin(phi), std::cos(phi)));
  }
  for (const Station& st : stations) sections.push_back(make(st, 0.0f, 1.0f));
  for (int i = 1; i <= kCapRings; ++i) {
    const float phi = 0.5f * kPi * float(i) / float(kCapRings + 1);
    sections.push_back(make(final, capEnd * std::sin(phi), std::cos(phi)));
  }
  const glm::vec3 startPole = from + axis * first.t - dir * capStart + v * first.offsetV;
  const glm::vec3 endPole = from + axis * final.t + dir * capEnd + v * final.offsetV;
  return sweep(sections, startPole, endPole, segmentsAround, material);
}

MeshPart capsule(const glm::vec3& a, const glm::vec3& b, float radiusA, float radiusB,
                 const glm::vec3& side, int segmentsAround, const char* material) {
  return loft(a, b, side, {{0.0f, radiusA, radiusA, 2.0f, 0.0f}, {1.0f, radiusB, radiusB, 2.0f, 0.0f}},
              1.0f, segmentsAround, material);
}

MeshPart ellipsoid(const glm::vec3& centre, const glm::vec3& axis, const glm::vec3& side,
                   float radiusAlong, float radiusU, float radiusV, int segmentsAround,
                   int capRings, const char* material) {
  const float cap = radiusAlong / std::fmin(radiusU, radiusV);
  return loft(centre, centre + glm::normalize(axis), side, {{0.0f, radiusU, radiusV, 2.0f, 0.0f}}, cap,
              segmentsAround, material, capRings);
}

MeshPart superellipsoid(const glm::vec3& centre, const glm::vec3& radii, float northSouth,
                        float eastWest, int segmentsAround, int rings, const char* material) {
  std::vector<Section> sections;
  const float p = 2.0f / northSouth;
  for (int i = 1; i < rings; ++i) {  // from the bottom pole (-y) to the top (+y)
    const float phi = kPi * float(i) / float(rings);
    Section s;
    s.centre = centre + glm::vec3(0.0f, -radii.y * signedPower(std::cos(phi), p), 0.0f);
    const float scale = signedPower(std::sin(phi), p);
    s.axisU = {1.0f, 0.0f, 0.0f};
    s.axisV = {0.0f, 0.0f, 1.0f};
    s.radiusU = radii.x * scale;
    s.radiusV = radii.z * scale;
    s.exponent = eastWest;
    sections.push_back(s);
  }
  return sweep(sections, centre - glm::vec3(0.0f, radii.y, 0.0f), centre + glm::vec3(0.0f, radii.y, 0.0f),
               segmentsAround, material);
}

}  // namespace animconv::figure
