// Built with -fno-math-errno, so a square root is one instruction a loop can vectorize, and
// -ffp-contract=off, so no lane fuses a multiply and an add that the one-by-one path rounds
// twice (src/render/CMakeLists.txt). Each loop is cloned for AVX2 and AVX-512, picked at
// load time by the CPU; without FMA each clone rounds alike, so the frame's bytes do not
// depend on which one runs.
#include "render/tile_lanes.h"

#include <algorithm>

#include "render/light_sampling.h"
#include "render/shading.h"
#include "render/shadow_filter.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define ANIMCONV_SIMD_CLONES __attribute__((target_clones("default", "avx2", "avx512f")))
#else
#define ANIMCONV_SIMD_CLONES  // elsewhere the baseline vector unit serves
#endif

namespace animconv::render {

ANIMCONV_SIMD_CLONES
void aimFilmRays(const CameraRig& camera, int width, int height, Vec2Lanes film, Vec3Lanes dir, size_t n) {
#pragma GCC ivdep
  for (size_t j = 0; j < n; ++j) dir.set(j, camera.direction(film[j], width, height));
}

ANIMCONV_SIMD_CLONES
void finishHits(HitBatch& batch) {
  const size_t n = batch.size();
  const Vec3Lanes position = batch.position, normal = batch.normal, geometric = batch.geometric;
  const Vec3Lanes toViewer = batch.toViewer, origin = batch.origin;
#pragma GCC ivdep
  for (size_t j = 0; j < n; ++j) {
    glm::vec3 nj = normal[j], gj = geometric[j];
    unitNormals(nj, gj);
    origin.set(j, faceViewer(position[j], nj, gj, toViewer[j]));
    normal.set(j, nj), geometric.set(j, gj);
  }
}

ANIMCONV_SIMD_CLONES
void aimShadowRays(HitBatch& batch, const RenderLight& light, size_t l) {
  const size_t n = batch.size();
  const Vec3Lanes origin = batch.origin, position = batch.position, point = batch.lightPoint[l], dir = batch.rayDir;
  const Vec2Lanes disc = batch.lightDisc[l];
  const glm::vec3 centre = light.position;
  const float radius = light.radius;
  if (radius > 0.0f) {
#pragma GCC ivdep
    for (size_t j = 0; j < n; ++j) {
      const glm::vec3 target = pointOnSphereLight(centre, radius, position[j], disc[j]);
      point.set(j, target);
      dir.set(j, target - origin[j]);
    }
  } else {
#pragma GCC ivdep
    for (size_t j = 0; j < n; ++j) {
      point.set(j, centre);
      dir.set(j, centre - origin[j]);
    }
  }
}

ANIMCONV_SIMD_CLONES
void aimAmbientRays(HitBatch& batch, size_t a) {
  const size_t n = batch.size();
  const Vec3Lanes normal = batch.normal, geometric = batch.geometric, dir = batch.rayDir;
  const Vec2Lanes disc = batch.ambientDisc[a];
#pragma GCC ivdep
  for (size_t j = 0; j < n; ++j) dir.set(j, ambientDirection(disc[j], normal[j], geometric[j]));
}

namespace {

// One light's share of every hit's radiance, and of the light split for the shadow filter;
// a template, so neither loop asks per lane whether the light casts shadows or lights the
// figures only.
template <bool Shadows, bool FiguresOnly>
[[gnu::always_inline]] inline void addLight(HitBatch& batch, const RenderLight& light, size_t shadowed) {
  const size_t n = batch.size();
  const Vec3Lanes position = batch.position, normal = batch.normal, toViewer = batch.toViewer;
  const Vec3Lanes albedo = batch.albedo, radiance = batch.radiance, unblocked = batch.unblocked;
  const Vec3Lanes shadowLight = batch.shadowLight;
  float* shadowBlocked = batch.shadowBlocked;
  const float* specular = batch.specular;
  const float* shininess = batch.shininess;
  const float* figure = batch.figure;
  const glm::vec3 irradiance = light.irradiance, centre = light.position;
  const float reference = light.referenceDistance2;
  const Vec3Lanes point = Shadows ? batch.lightPoint[shadowed] : Vec3Lanes{};
  const float* open = Shadows ? batch.lightOpen[shadowed] : nullptr;
#pragma GCC ivdep
  for (size_t j = 0; j < n; ++j) {
    glm::vec3 target = centre;
    if constexpr (Shadows) target = point[j];
    const glm::vec3 add = lightTerm(irradiance, reference, position[j], normal[j], toViewer[j], albedo[j],
                                    Reflectance{specular[j], shininess[j]}, target);
    bool lit = true;
    if constexpr (FiguresOnly) lit = figure[j] > 0.0f;
    const glm::vec3 shown = lit ? add : glm::vec3(0.0f);
    bool reaches = lit;
    if constexpr (Shadows) reaches = open[j] > 0.0f && lit;
    radiance.set(j, radiance[j] + (reaches ? add : glm::vec3(0.0f)));
    unblocked.set(j, unblocked[j] + shown);
    if constexpr (Shadows) {
      shadowLight.set(j, shadowLight[j] + shown);
      shadowBlocked[j] += reaches ? 0.0f : luminance(shown);
    }
  }
}

}  // namespace

ANIMCONV_SIMD_CLONES
void shadeHits(HitBatch& batch, const LightRig& rig, int aoSamples) {
  const size_t n = batch.size();
  const Vec3Lanes albedo = batch.albedo, radiance = batch.radiance, unblocked = batch.unblocked;
  const Vec3Lanes ambientLight = batch.ambientLight;
  for (const Vec3Lanes& v : {radiance, unblocked, batch.shadowLight})
    std::fill_n(v.x, n, 0.0f), std::fill_n(v.y, n, 0.0f), std::fill_n(v.z, n, 0.0f);
  std::fill_n(batch.shadowBlocked, n, 0.0f);
  size_t shadowed = 0;
  for (const RenderLight& light : rig.lights) {
    if (light.castsShadow && light.figuresOnly) addLight<true, true>(batch, light, shadowed++);
    else if (light.castsShadow) addLight<true, false>(batch, light, shadowed++);
    else if (light.figuresOnly) addLight<false, true>(batch, light, shadowed);
    else addLight<false, false>(batch, light, shadowed);
  }
  // Ambient light, in the share of the ambient rays nothing blocked.
  const glm::vec3 ambient = rig.ambient;
  const float count = static_cast<float>(std::max(aoSamples, 1));
  const float* open = batch.ambientOpen;
  float* ambientBlocked = batch.ambientBlocked;
#pragma GCC ivdep
  for (size_t j = 0; j < n; ++j) {
    const glm::vec3 sky = ambient * albedo[j];
    radiance.set(j, radiance[j] + sky * (open[j] / count));
    unblocked.set(j, unblocked[j] + sky);
    ambientLight.set(j, sky);
    ambientBlocked[j] = luminance(sky) * (1.0f - open[j] / count);
  }
}

}  // namespace animconv::render
