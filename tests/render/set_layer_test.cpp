// The set layer's tile test (render/set_layer.h): it may only skip what no figure can reach.
// For every tile of every frame of the synthetic clip, each film ray and set ray that meets a
// figure box must belong to a part of the tile the test calls reachable; and the test must
// skip something, or it would be no test. Only the samples some figure may shadow during the
// clip keep their rays, within the layer's budget. A film ray that meets a figure passes
// through a pixel of the frame's film mask.
#include <catch2/catch.hpp>

#include <thread>

#include "render/animation_clip.h"
#include "render/box.h"
#include "render/cmj_table.h"
#include "render/integrator.h"
#include "render/light_sampling.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/sampler.h"
#include "render/set_layer.h"
#include "render/shadow_filter.h"
#include "render/still_plate.h"
#include "scene/scene.h"
#include "synthetic_clip.h"

using namespace animconv;
using namespace animconv::render;

TEST_CASE("the set layer's tile test skips only rays that no figure box can meet", "[render]") {
  test::SyntheticWorld synthetic("render-tile-reach");
  const scene::Scene& scene = synthetic.scene;
  const AnimationClip& clip = synthetic.clip;
  RenderScene& world = synthetic.world;
  FrameSettings s;
  s.width = 160, s.height = 90, s.spp = 4, s.seed = scene.seed;
  const CameraRig camera = synthetic.camera(static_cast<float>(s.width) / static_cast<float>(s.height));
  const LightRig lights = lightsFor(scene);
  const SetLayer layer(world, camera, lights, s, world.figureSpace(clip, 0, clip.frameCount - 1));
  REQUIRE(layer.complete());
  const auto film = CmjTable::of(static_cast<uint32_t>(s.spp));
  size_t met = 0, skipped = 0, wrong = 0, reachable = 0, seen = 0, covered = 0, inBox = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int64_t f = 0; f < clip.frameCount; ++f) {
    world.update(clip.pose(f));
    const auto& boxes = world.figureBoxes();
    const SetLayer::FigureReach figures = layer.figures(boxes, world.figurePartBoxes());
    for (int y0 = 0; y0 < s.height; y0 += kTileSize)
      for (int x0 = 0; x0 < s.width; x0 += kTileSize) {
        const int x1 = std::min(x0 + kTileSize, s.width), y1 = std::min(y0 + kTileSize, s.height);
        const SetLayer::TileReach reach = layer.reach(figures, x0, y0, x1, y1);
        skipped += (reach.film ? 0 : 1) + (reach.ambient ? 0 : 1);
        for (size_t l = 0; l < reach.shadows; ++l) skipped += reach.shadow[l] ? 0 : 1;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x)
            for (int i = 0; i < s.spp; ++i) {
              const size_t k = (static_cast<size_t>(y) * static_cast<size_t>(s.width) + static_cast<size_t>(x)) *
                                   static_cast<size_t>(s.spp) + static_cast<size_t>(i);
              const uint32_t pattern = pixelPattern(pixelKey(s.seed, kStillFrame, x, y), kFilmDimension);
              const glm::vec3 dir = camera.direction(x, y, film->square(static_cast<uint32_t>(i), pattern), s.width, s.height);
              if (segmentMeetsAny(boxes, camera.eye, dir, layer.distance(k))) {
                ++met, ++inBox;
                wrong += reach.film ? 0 : 1;
                // A film ray that meets a figure passes through a pixel the film mask covers.
                RTCRayHit rh;
                rh.ray = makeRay(camera.eye, dir, layer.distance(k));
                rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(world.figureScene(), &ctx, &rh);
                if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                  ++seen;
                  wrong += figures.covers(x, y) ? 0 : 1;
                }
              }
              covered += figures.covers(x, y) ? 1 : 0;
              if (!layer.reachable(k)) continue;
              ++reachable;
              const SetLayer::Ray* rays = layer.rays(k);
              for (size_t j = 0; j < layer.raysPerSample(); ++j)
                if (segmentMeetsAny(boxes, layer.origin(k), rays[j].dir, layer.rayLength(j))) {
                  ++met;
                  wrong += reach.ray(j) ? 0 : 1;
                }
            }
      }
  }
  CHECK(wrong == 0);
  CHECK(met > 1000);     // the figures are in view and cast onto the set
  CHECK(seen > 1000);
  INFO("film samples: " << seen << " meet a figure, " << inBox << " its box, " << covered << " lie in the mask");
  CHECK(covered < inBox);  // the mask is tighter than the figures' boxes
  CHECK(skipped > 100);  // and most tiles are far from them
  // Only the samples a figure may shadow keep their rays: some, not all.
  const size_t samples = static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * static_cast<size_t>(s.spp);
  CHECK(layer.recordCount() > 0);
  CHECK(layer.recordCount() < samples / 2);
  CHECK(reachable == layer.recordCount() * static_cast<size_t>(clip.frameCount));
  CHECK(layer.bytes() == SetLayer::fixedBytesFor(s) + layer.recordCount() * (sizeof(glm::vec3) + layer.raysPerSample() * sizeof(SetLayer::Ray)));
}

TEST_CASE("a set layer whose records outgrow their budget is not complete", "[render]") {
  test::SyntheticWorld synthetic("render-layer-budget");
  RenderScene& world = synthetic.world;
  FrameSettings s;
  s.width = 64, s.height = 36, s.spp = 1, s.seed = synthetic.scene.seed;
  world.update(synthetic.clip.pose(0));
  const CameraRig camera = synthetic.camera(static_cast<float>(s.width) / static_cast<float>(s.height));
  const LightRig lights = lightsFor(synthetic.scene);
  const std::vector<Box> space = world.figureSpace(synthetic.clip, 0, synthetic.clip.frameCount - 1);
  const SetLayer whole(world, camera, lights, s, space);
  REQUIRE(whole.complete());
  REQUIRE(whole.recordCount() > 0);
  const size_t recordBytes = whole.bytes() - SetLayer::fixedBytesFor(s);
  CHECK(SetLayer(world, camera, lights, s, space, recordBytes).complete());
  CHECK_FALSE(SetLayer(world, camera, lights, s, space, recordBytes - 1).complete());
  // With the figures nowhere, no sample keeps rays.
  CHECK(SetLayer(world, camera, lights, s, {}).recordCount() == 0);
}

TEST_CASE("a layer built on its camera's still plate takes the samples' light from it and traces only their rays",
          "[render]") {
  test::SyntheticWorld synthetic("render-layer-plate");
  RenderScene& world = synthetic.world;
  FrameSettings s;
  s.width = 64, s.height = 36, s.spp = 4, s.seed = synthetic.scene.seed;
  const CameraRig camera = synthetic.camera(static_cast<float>(s.width) / static_cast<float>(s.height));
  const LightRig lights = lightsFor(synthetic.scene);
  const std::vector<Box> space = world.figureSpace(synthetic.clip, 0, synthetic.clip.frameCount - 1);
  const SetLayer traced(world, camera, lights, s, space);
  REQUIRE(traced.complete());
  const std::shared_ptr<const StillPlate> plate = traceStillPlate(world, camera, lights, s);
  REQUIRE(plate->samplesPerPixel() == 4);
  REQUIRE(plate->bytes() == StillPlate::bytesFor(64 * 36, 4));

  // The plate alone (no figures) holds the samples' light and distance a layer for the
  // figures traces: neither depends on the figures.
  const size_t samples = plate->sampleLight.size();
  size_t lit = 0;
  for (size_t k = 0; k < samples; ++k) {
    REQUIRE(plate->sampleLight[k] == traced.light(k));
    REQUIRE(plate->sampleDistance[k] == traced.distance(k));
    lit += plate->sampleLight[k] != glm::vec3(0.0f) ? 1 : 0;
  }
  REQUIRE(lit > samples / 2);

  // A layer on the plate keeps the same records, and its samples' light is the plate's, not
  // traced again: a marked plate shows its marks.
  auto marked = std::make_shared<StillPlate>(*plate);
  for (size_t k = 0; k < samples; ++k) marked->sampleLight[k] = glm::vec3(static_cast<float>(k));
  const SetLayer onPlate(world, camera, lights, s, space, SIZE_MAX, marked);
  REQUIRE(onPlate.complete());
  CHECK(onPlate.recordCount() == traced.recordCount());
  CHECK(onPlate.bytes() == traced.bytes());
  size_t sameRecords = 0;
  for (size_t k = 0; k < samples; ++k) {
    CHECK(onPlate.light(k) == glm::vec3(static_cast<float>(k)));
    CHECK(onPlate.distance(k) == traced.distance(k));
    if (onPlate.reachable(k) != traced.reachable(k)) continue;
    if (!traced.reachable(k)) {
      ++sameRecords;
      continue;
    }
    bool same = onPlate.origin(k) == traced.origin(k);
    for (size_t j = 0; j < traced.raysPerSample(); ++j)
      same = same && onPlate.rays(k)[j].dir == traced.rays(k)[j].dir && onPlate.rays(k)[j].radiance == traced.rays(k)[j].radiance;
    sameRecords += same ? 1 : 0;
  }
  CHECK(sameRecords == samples);
  // A plate of other settings is not used: the layer traces its own.
  auto other = std::make_shared<StillPlate>(64 * 36, 1);
  const SetLayer retraced(world, camera, lights, s, space, SIZE_MAX, other);
  CHECK(retraced.plate() != other);
  CHECK(retraced.light(samples - 1) == traced.light(samples - 1));
}

TEST_CASE("a frame drawn on the shadow film kept from earlier frames, of its plate or another, gives the bytes of "
          "a frame drawn first",
          "[render]") {
  // The film keeps a still pixel that no figure comes near from the last frame on the same
  // plate (ShadowFilm::plain): the frames before must change nothing. Each thread has its own
  // film, so a frame drawn on a new thread is drawn on a fresh one.
  test::SyntheticWorld synthetic("render-film-kept");
  RenderScene& world = synthetic.world;
  FrameSettings s;
  s.width = 64, s.height = 36, s.spp = 4, s.seed = synthetic.scene.seed;
  REQUIRE(shadowFilterRadius(s.spp) > 0);
  const float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  const CameraRig near = synthetic.camera(aspect);
  const CameraRig far = CameraRig::lookAt(near.eye + glm::vec3(0.6f, 0.3f, 1.2f), glm::vec3(0.0f, 1.1f, 0.0f), 34.0f, aspect);
  const LightRig lights = lightsFor(synthetic.scene);
  const std::vector<Box> space = world.figureSpace(synthetic.clip, 0, synthetic.clip.frameCount - 1);
  const SetLayer onNear(world, near, lights, s, space), onFar(world, far, lights, s, space);
  REQUIRE(onNear.complete());
  REQUIRE(onFar.complete());
  struct Draw {
    int64_t frame;
    const CameraRig* camera;
    const SetLayer* layer;
  };
  auto drawOnOneThread = [&](const std::vector<Draw>& draws) {
    std::vector<std::vector<float>> images;
    std::thread([&] {
      for (const Draw& d : draws) {
        world.update(synthetic.clip.pose(d.frame));
        images.push_back(renderFrame(world, *d.camera, lights, s, d.frame, nullptr, nullptr, d.layer).rgb);
      }
    }).join();
    return images;
  };
  const int64_t last = synthetic.clip.frameCount - 1;
  std::vector<Draw> sequence;
  for (int64_t f = 0; f <= last; ++f) sequence.push_back({f, &near, &onNear});
  sequence.push_back({last, &far, &onFar});
  sequence.push_back({last, &near, nullptr});  // the whole scene, no layer
  sequence.push_back({last, &near, &onNear});
  const std::vector<std::vector<float>> kept = drawOnOneThread(sequence);
  for (size_t i = 0; i < sequence.size(); ++i) {
    INFO("draw " << i << ": frame " << sequence[i].frame);
    CHECK(kept[i] == drawOnOneThread({sequence[i]}).front());
  }
  // The frames differ, or the film would have nothing to forget.
  CHECK(kept[0] != kept[static_cast<size_t>(last)]);
  CHECK(kept[static_cast<size_t>(last)] != kept[static_cast<size_t>(last) + 1]);
}
