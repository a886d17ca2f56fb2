#pragma once
// The shapes a Jack-like figure is made of (Badler et al.'s Jack: smooth rigid segments):
// swept superelliptic sections closed by two poles, which give capsules, tapered limbs,
// superellipsoids and the lofted torso and head. Every surface is closed.
#include <vector>

#include <glm/vec3.hpp>

#include "figure/mesh.h"

namespace animconv::figure {

// One cross-section of a sweep: centre, two axes spanning its plane, half-extents along
// them, and a superellipse exponent (2 = ellipse, larger = squarer).
struct Section {
  glm::vec3 centre{0.0f};
  glm::vec3 axisU{1.0f, 0.0f, 0.0f};
  glm::vec3 axisV{0.0f, 0.0f, 1.0f};
  float radiusU = 0.0f;
  float radiusV = 0.0f;
  float exponent = 2.0f;
};

// Closed rings of points (all the same size), a pole at each end: a closed surface.
// Vertex order: start pole, ring 0, ring 1, ..., end pole (so morph offsets can be built
// from a second set of rings with the same layout).
MeshPart ringSurface(const std::vector<std::vector<glm::vec3>>& rings, const glm::vec3& startPole,
                     const glm::vec3& endPole, const char* material);

// Rings through the sections, a pole at each end: a closed surface.
MeshPart sweep(const std::vector<Section>& sections, const glm::vec3& startPole,
               const glm::vec3& endPole, int segmentsAround, const char* material);

// A profile station along a straight segment: t in [0,1] from `from` to `to`.
struct Station {
  float t = 0.0f;
  float radiusU = 0.0f;  // along `side`
  float radiusV = 0.0f;  // along axis x side
  float exponent = 2.0f;
  float offsetV = 0.0f;  // centre shifted along the V axis (a belly, a calf)
};

// A straight loft from `from` to `to` through the stations, each end closed by a rounded
// cap as deep as `capFraction` of the end radius (1 = hemispherical).
MeshPart loft(const glm::vec3& from, const glm::vec3& to, const glm::vec3& side,
              const std::vector<Station>& stations, float capFraction, int segmentsAround,
              const char* material, int capRings = 5);

// An ellipsoid with semi-axis `radiusAlong` on `axis` and the two others on `side` and
// axis x side: eyeballs, irises, fingertips.
MeshPart ellipsoid(const glm::vec3& centre, const glm::vec3& axis, const glm::vec3& side,
                   float radiusAlong, float radiusU, float radiusV, int segmentsAround,
                   int capRings, const char* material);

// A capsule: a cylinder of `radius` between two points with hemispherical ends.
MeshPart capsule(const glm::vec3& a, const glm::vec3& b, float radiusA, float radiusB,
                 const glm::vec3& side, int segmentsAround, const char* material);

// A superellipsoid (Barr 1981) with semi-axes `radii` along x, y, z; `eastWest` shapes the
// horizontal sections and `northSouth` the vertical profile (2 = ellipsoid).
MeshPart superellipsoid(const glm::vec3& centre, const glm::vec3& radii, float northSouth,
                        float eastWest, int segmentsAround, int rings, const char* material);

}  // namespace animconv::figure
