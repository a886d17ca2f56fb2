// The tile's SIMD loops (render/tile_lanes.h) against the one-by-one functions the set layer
// calls (render/light_sampling.h, render/shading.h): on random hits every lane must give the
// very bits a call gives. If a clone fused a multiply-add or took an approximate square root,
// the set layer and the tiles would light a point differently, and frames would depend on
// the CPU's instruction set.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include <glm/geometric.hpp>

#include "render/camera.h"
#include "render/hit_batch.h"
#include "render/light_sampling.h"
#include "render/render_scene.h"
#include "render/shading.h"
#include "render/tile_lanes.h"

using namespace animconv::render;

namespace {

bool sameBits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A key light with a disc and shadows, a fill, and a rim that lights the figures only.
LightRig testRig() {
  LightRig rig;
  rig.lights.push_back({{2.0f, 3.0f, 2.5f}, {1.1f, 1.0f, 0.9f}, 0.3f, true, false, 9.0f});
  rig.lights.push_back({{-3.0f, 2.0f, 1.0f}, {0.3f, 0.32f, 0.4f}, 0.0f, false, false, 12.0f});
  rig.lights.push_back({{0.0f, 2.5f, -3.0f}, {0.5f, 0.5f, 0.55f}, 0.0f, false, true, 10.0f});
  rig.ambient = {0.05f, 0.055f, 0.06f};
  return rig;
}

struct RandomHits {
  static constexpr size_t kCount = 1001;  // no SIMD width divides it
  std::mt19937 rng{11};
  std::uniform_real_distribution<float> u{-1.0f, 1.0f};
  glm::vec3 vec() { return {u(rng), u(rng), u(rng)}; }
  glm::vec2 disc() {
    glm::vec2 d(u(rng), u(rng));
    return glm::length(d) < 1.0f ? d : 0.5f * d;
  }
};

}  // namespace

TEST_CASE("film rays aimed in SIMD lanes match the camera's direction bit for bit", "[render]") {
  const CameraRig camera = CameraRig::lookAt({0.3f, 1.5f, 4.0f}, {0.0f, 1.2f, 0.0f}, 35.0f, 16.0f / 9.0f);
  HitBatch batch;
  batch.reset(RandomHits::kCount, 1, 1);
  RandomHits r;
  std::uniform_real_distribution<float> film(0.0f, 1.0f);
  for (size_t j = 0; j < RandomHits::kCount; ++j) batch.film.set(j, {1280.0f * film(r.rng), 720.0f * film(r.rng)});
  aimFilmRays(camera, 1280, 720, batch.film, batch.rayDir, RandomHits::kCount);
  size_t differ = 0;
  for (size_t j = 0; j < RandomHits::kCount; ++j) differ += sameBits(batch.rayDir[j], camera.direction(batch.film[j], 1280, 720)) ? 0 : 1;
  CHECK(differ == 0);
}

TEST_CASE("hits finished and lit in SIMD lanes match the one-by-one path bit for bit", "[render]") {
  const LightRig rig = testRig();
  const std::vector<size_t> shadowLights = shadowLightsOf(rig);
  REQUIRE(shadowLights.size() == 1);
  const int aoSamples = 2;
  Material skin;
  skin.albedo = {0.8f, 0.6f, 0.5f}, skin.specular = 0.05f, skin.shininess = 14.0f;
  Material iris;
  iris.albedo = {0.2f, 0.3f, 0.4f}, iris.specular = 0.9f, iris.shininess = 120.0f;

  HitBatch batch;
  batch.reset(RandomHits::kCount, shadowLights.size(), aoSamples);
  RandomHits r;
  std::vector<SurfaceHit> before;  // as RenderScene::surfaceBeforeUnit leaves them
  for (size_t j = 0; j < RandomHits::kCount; ++j) {
    SurfaceHit h;
    h.position = r.vec() + glm::vec3(0.0f, 1.0f, 0.0f);
    h.normal = 3.0f * r.vec(), h.geometric = 2.0f * r.vec();
    if (j % 97 == 0) h.geometric = glm::vec3(0.0f);  // a degenerate triangle
    h.material = j % 3 ? &skin : &iris;
    h.figure = j % 2 == 0;
    before.push_back(h);
    batch.add();
    batch.position.set(j, h.position), batch.normal.set(j, h.normal), batch.geometric.set(j, h.geometric);
    batch.toViewer.set(j, glm::normalize(glm::vec3(0.2f, 0.4f, 3.0f) - h.position));
    batch.albedo.set(j, h.material->albedo);
    const Reflectance refl = Reflectance::of(*h.material);
    batch.specular[j] = refl.specular, batch.shininess[j] = refl.shininess;
    batch.figure[j] = h.figure ? 1.0f : 0.0f;
    batch.lightDisc[0].set(j, r.disc());
    for (int a = 0; a < aoSamples; ++a) batch.ambientDisc[static_cast<size_t>(a)].set(j, r.disc());
    batch.lightOpen[0][j] = j % 5 ? 1.0f : 0.0f;
    batch.ambientOpen[j] = static_cast<float>(j % 3);
  }

  finishHits(batch);
  std::vector<SurfaceHit> hits = before;
  size_t differ = 0;
  for (size_t j = 0; j < hits.size(); ++j) {
    unitNormals(hits[j].normal, hits[j].geometric);
    const glm::vec3 origin = prepareHit(hits[j], batch.toViewer[j]);
    differ += sameBits(origin, batch.origin[j]) && sameBits(hits[j].normal, batch.normal[j]) &&
                      sameBits(hits[j].geometric, batch.geometric[j]) ? 0 : 1;
  }
  CHECK(differ == 0);

  aimShadowRays(batch, rig.lights[shadowLights[0]], 0);
  differ = 0;
  for (size_t j = 0; j < hits.size(); ++j) {
    const glm::vec3 target = pointOnLight(rig.lights[0], hits[j].position, batch.lightDisc[0][j]);
    differ += sameBits(target, batch.lightPoint[0][j]) && sameBits(target - batch.origin[j], batch.rayDir[j]) ? 0 : 1;
  }
  CHECK(differ == 0);

  for (size_t a = 0; a < static_cast<size_t>(aoSamples); ++a) {
    aimAmbientRays(batch, a);
    differ = 0;
    for (size_t j = 0; j < hits.size(); ++j)
      differ += sameBits(ambientDirection(batch.ambientDisc[a][j], hits[j].normal, hits[j].geometric), batch.rayDir[j]) ? 0 : 1;
    CHECK(differ == 0);
  }

  shadeHits(batch, rig, aoSamples);
  differ = 0;
  size_t dark = 0;
  for (size_t j = 0; j < hits.size(); ++j) {
    const glm::vec3 albedo = albedoAt(hits[j]);
    glm::vec3 expected(0.0f);
    for (const RenderLight& light : rig.lights) {
      if (light.castsShadow && batch.lightOpen[0][j] == 0.0f) continue;
      const glm::vec3 target = light.castsShadow ? batch.lightPoint[0][j] : light.position;
      if (lights(light, hits[j])) expected += lightTerm(light, hits[j], albedo, batch.toViewer[j], target);
    }
    expected += rig.ambient * albedo * (batch.ambientOpen[j] / static_cast<float>(aoSamples));
    differ += sameBits(expected, batch.radiance[j]) ? 0 : 1;
    dark += expected == glm::vec3(0.0f) ? 1 : 0;
  }
  CHECK(differ == 0);
  CHECK(dark < hits.size() / 4);  // the lights do reach most hits: the comparison is not of zeros
}
