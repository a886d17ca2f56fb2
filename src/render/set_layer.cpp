#include "render/set_layer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <limits>

#include "render/integrator.h"
#include "render/light_sampling.h"
#include "render/sampler.h"
#include "render/shading.h"

namespace animconv::render {

size_t SetLayer::bytesFor(const FrameSettings& s, const LightRig& lights) {
  const size_t samples = static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * static_cast<size_t>(s.spp);
  const size_t rays = shadowLightsOf(lights).size() + static_cast<size_t>(s.aoSamples);
  return samples * (sizeof(Sample) + rays * sizeof(Ray));
}

SetLayer::SetLayer(const RenderScene& scene, const CameraRig& camera, const LightRig& rig, const FrameSettings& s) {
  const std::vector<size_t> shadowLights = shadowLightsOf(rig);
  raysPerSample_ = shadowLights.size() + static_cast<size_t>(s.aoSamples);
  const auto spp = static_cast<uint32_t>(s.spp);
  const std::shared_ptr<const CmjTable> filmSamples = CmjTable::of(spp);
  const LightSamplers lightSamplers(spp, static_cast<uint32_t>(s.aoSamples));
  samples_.resize(static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * spp);
  rays_.resize(samples_.size() * raysPerSample_);
  tbb::parallel_for(tbb::blocked_range<int>(0, s.height), [&](const tbb::blocked_range<int>& rows) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    std::vector<RTCRay> occlusion;
    std::vector<glm::vec3> lightPoints;
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < s.width; ++x) {
        const uint64_t key = pixelKey(s.seed, kStillFrame, x, y);
        const uint32_t film = pixelPattern(key, kFilmDimension);
        const LightPatterns patterns = lightPatterns(key, shadowLights.size());
        for (uint32_t i = 0; i < spp; ++i) {
          const size_t k = (static_cast<size_t>(y) * static_cast<size_t>(s.width) + static_cast<size_t>(x)) * spp + i;
          const glm::vec3 dir = camera.direction(x, y, filmSamples->square(i, film), s.width, s.height);
          RTCRayHit rh;
          rh.ray = makeRay(camera.eye, dir, std::numeric_limits<float>::infinity());
          rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene.setScene(), &ctx, &rh);
          Sample& out = samples_[k];
          out.dir = dir;
          if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
            out.distance = std::numeric_limits<float>::infinity();
            out.base = background(dir);
            continue;  // its rays stay empty: they carry no light
          }
          SurfaceHit hit = scene.surface(rh);
          const glm::vec3 toViewer = -dir;
          out.distance = rh.ray.tfar;
          out.origin = prepareHit(hit, toViewer);
          occlusion.clear();
          lightPoints.clear();
          appendOcclusionRays(hit, out.origin, rig, shadowLights, patterns, lightSamplers, i, s.aoDistance, occlusion,
                              lightPoints);
          const glm::vec3 albedo = albedoAt(hit);
          for (const RenderLight& light : rig.lights)
            if (!light.castsShadow && lights(light, hit))
              out.base += lightTerm(light, hit, albedo, toViewer, light.position);
          Ray* r = &rays_[k * raysPerSample_];
          for (size_t j = 0; j < occlusion.size(); ++j) {
            r[j].dir = {occlusion[j].dir_x, occlusion[j].dir_y, occlusion[j].dir_z};
            r[j].tfar = occlusion[j].tfar;
            rtcOccluded1(scene.setScene(), &ctx, &occlusion[j]);
            if (occlusion[j].tfar < 0.0f) continue;  // the set blocks it: it carries nothing
            if (j < shadowLights.size()) {
              const RenderLight& light = rig.lights[shadowLights[j]];
              if (lights(light, hit)) r[j].radiance = lightTerm(light, hit, albedo, toViewer, lightPoints[j]);
            } else {
              r[j].radiance = rig.ambient * albedo / static_cast<float>(s.aoSamples);
            }
          }
        }
      }
  });
}

}  // namespace animconv::render
