// The set layer's tile test (render/set_layer.h): it may only skip what no figure can reach.
// For every tile of every frame of the synthetic clip, each film ray and set ray that meets a
// figure box must belong to a part of the tile the test calls reachable; and the test must
// skip something, or it would be no test.
#include <catch2/catch.hpp>

#include "render/animation_clip.h"
#include "render/box.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/render_scene.h"
#include "render/set_layer.h"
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
  glm::vec3 lo, hi;
  world.figureBounds(clip.pose(0), lo, hi);
  const CameraRig camera = cameraFor(scene, hi.y, static_cast<float>(s.width) / static_cast<float>(s.height));
  const LightRig lights = lightsFor(scene);
  const SetLayer layer(world, camera, lights, s);
  size_t met = 0, skipped = 0, wrong = 0;
  for (int64_t f = 0; f < clip.frameCount; ++f) {
    world.update(clip.pose(f));
    const auto& boxes = world.figureBoxes();
    const SetLayer::FigureReach figures = layer.figures(boxes);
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
              const SetLayer::Sample& sample = layer.sample(k);
              if (segmentMeetsAny(boxes, camera.eye, sample.dir, sample.distance)) {
                ++met;
                wrong += reach.film ? 0 : 1;
              }
              if (!std::isfinite(sample.distance)) continue;
              const SetLayer::Ray* rays = layer.rays(k);
              for (size_t j = 0; j < layer.raysPerSample(); ++j)
                if (segmentMeetsAny(boxes, sample.origin, rays[j].dir, rays[j].tfar)) {
                  ++met;
                  wrong += reach.ray(j) ? 0 : 1;
                }
            }
      }
  }
  CHECK(wrong == 0);
  CHECK(met > 1000);     // the figures are in view and cast onto the set
  CHECK(skipped > 100);  // and most tiles are far from them
}
