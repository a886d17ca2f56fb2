// The set layer keeps the still set's own shadows for the whole clip, and each frame takes
// off what the figures block (render/set_layer.h). These tests render the synthetic clip
// (Gilbert's arm swings 60 degrees, his jaw opens, George bobs) through ClipFrames, as
// `animconv render` does, and check that nothing of a figure's shadow is kept from another
// frame, that the set far from the figures does not change when they move, and that how a
// clip is cut into layer spans or chunks changes no byte.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "render/animation_clip.h"
#include "render/clip_frames.h"
#include "render/image_io.h"
#include "render/integrator.h"
#include "render/light_sampling.h"
#include "render/set_layer.h"
#include "scene/scene.h"
#include "synthetic_clip.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::render;

namespace {

FrameSettings settingsFor(const scene::Scene& scene, int width, int height, int spp) {
  FrameSettings s;
  s.width = width, s.height = height, s.spp = spp, s.seed = scene.seed;
  return s;
}

float luminanceAt(const Image& image, size_t pixel) {
  // Rec. 709
  return 0.2126f * image.rgb[3 * pixel] + 0.7152f * image.rgb[3 * pixel + 1] + 0.0722f * image.rgb[3 * pixel + 2];
}

// What the centre of each pixel sees in the frame the world is posed for: the set point, if
// no figure is in front of it, and how much of the key light's disc the figures hide from it
// (its centre and eight points on its rim).
struct CentreView {
  std::vector<bool> seesSet;
  std::vector<float> figureShadow;
};

CentreView centreView(RenderScene& world, const CameraRig& camera, const LightRig& rig, int width, int height) {
  const RenderLight& key = rig.lights[shadowLightsOf(rig).at(0)];
  CentreView v;
  v.seesSet.assign(static_cast<size_t>(width * height), false);
  v.figureShadow.assign(static_cast<size_t>(width * height), 0.0f);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t p = static_cast<size_t>(y * width + x);
      const glm::vec3 dir = camera.direction(x, y, {0.5f, 0.5f}, width, height);
      RTCRayHit rh;
      rh.ray = makeRay(camera.eye, dir, 1e30f);
      rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(world.scene(), &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || world.surface(rh).figure) continue;
      v.seesSet[p] = true;
      const glm::vec3 point = camera.eye + rh.ray.tfar * dir;
      const glm::vec3 origin = point + 1e-3f * glm::normalize(camera.eye - point);
      for (int k = 0; k < 9; ++k) {
        const float phi = 0.785398f * static_cast<float>(k);
        const glm::vec2 disc = k == 8 ? glm::vec2(0.0f) : glm::vec2(std::cos(phi), std::sin(phi));
        const glm::vec3 target = pointOnLight(key, point, disc);
        RTCRay toKey = makeRay(origin, target - origin, kShadowRayReach);
        rtcOccluded1(world.figureScene(), &ctx, &toKey);
        v.figureShadow[p] += toKey.tfar < 0.0f ? 1.0f / 9.0f : 0.0f;
      }
    }
  return v;
}

}  // namespace

TEST_CASE("a figure's shadow on the set moves with the figure", "[render]") {
  test::SyntheticWorld synthetic("render-shadow-moves");
  const FrameSettings s = settingsFor(synthetic.scene, 160, 90, 4);
  ClipFrames frames(synthetic.scene, synthetic.clip, synthetic.shots, s, 0, synthetic.clip.frameCount - 1);
  const Image first = frames.render(0);  // the set layer is built here, for all six frames
  const CentreView before = centreView(frames.world(), frames.camera(), frames.lights(), s.width, s.height);
  const Image last = frames.render(5);
  const CentreView after = centreView(frames.world(), frames.camera(), frames.lights(), s.width, s.height);
  // Set points from which the figures hide half the key light more in one frame than in the
  // other are darker in that frame.
  size_t moved = 0, darker = 0;
  for (size_t p = 0; p < before.seesSet.size(); ++p) {
    const float change = after.figureShadow[p] - before.figureShadow[p];
    if (!before.seesSet[p] || !after.seesSet[p] || std::abs(change) < 0.5f) continue;
    ++moved;
    const float shadowed = change < 0 ? luminanceAt(first, p) : luminanceAt(last, p);
    const float lit = change < 0 ? luminanceAt(last, p) : luminanceAt(first, p);
    darker += shadowed < lit - 0.01f ? 1 : 0;
  }
  INFO(moved << " set pixels came into or out of a figure's shadow, " << darker << " of them darker in shadow");
  CHECK(moved > 20);
  CHECK(darker >= moved * 9 / 10);
}

TEST_CASE("the set where no figure comes near is unchanged by the figures' motion elsewhere", "[render]") {
  // Two clips that differ only in how far Gilbert's arm swings, each in its own layer.
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  const FrameSettings s = settingsFor(scene, 160, 90, 4);
  std::vector<AnimationClip> clips;
  std::vector<direction::ShotList> shots;  // the still two-shot written beside each clip
  for (const double swing : {60.0, 20.0}) {
    const auto glb = test::scratchDir("render-motion-elsewhere-" + std::to_string(static_cast<int>(swing))) / "animation.glb";
    test::writeSyntheticClip(glb, {6, 30, "synthetic-motion", swing});
    clips.push_back(AnimationClip::load(glb));
    shots.push_back(direction::readShots(glb.parent_path() / "shots.json"));
  }
  std::vector<Image> images;
  std::vector<bool> near(static_cast<size_t>(s.width * s.height), false);  // some frame's figures come near
  for (size_t c = 0; c < clips.size(); ++c) {
    const AnimationClip& clip = clips[c];
    ClipFrames frames(scene, clip, shots[c], s, 0, clip.frameCount - 1);
    for (const int64_t f : {int64_t{0}, int64_t{5}}) {
      images.push_back(frames.render(f));
      REQUIRE(frames.layer());
      const SetLayer::FigureReach figures = frames.layer()->figures(frames.world().figureBoxes(), frames.world().figurePartBoxes());
      for (int y0 = 0; y0 < s.height; y0 += kTileSize)
        for (int x0 = 0; x0 < s.width; x0 += kTileSize) {
          const int x1 = std::min(x0 + kTileSize, s.width), y1 = std::min(y0 + kTileSize, s.height);
          const SetLayer::TileReach reach = frames.layer()->reach(figures, x0, y0, x1, y1);
          if (!reach.film && !reach.anyRay()) continue;
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) near[static_cast<size_t>(y * s.width + x)] = true;
        }
    }
  }
  // The four frames: both clips at frames 0 and 5.
  size_t far = 0, differFar = 0, differNear = 0;
  for (size_t p = 0; p < near.size(); ++p) {
    bool same = true;
    for (const Image& image : images)
      for (int c = 0; c < 3; ++c) same = same && std::memcmp(&image.rgb[3 * p + c], &images[0].rgb[3 * p + c], 4) == 0;
    if (near[p]) differNear += same ? 0 : 1;
    else ++far, differFar += same ? 0 : 1;
  }
  INFO(far << " pixels far from every figure, " << differFar << " of them changed; " << differNear << " near ones changed");
  CHECK(far > near.size() / 10);  // much of the frame is far from the figures
  CHECK(differFar == 0);         // and is the same, bit for bit, in every frame of both clips
  CHECK(differNear > 100);       // while the figures and their shadows did move
}

TEST_CASE("layers of any span and renders of any chunks give the same frames", "[render]") {
  // George steps forward, so each frame's figures reach set samples the others do not. A
  // shorter span's layer keeps fewer samples' rays, so a tile one layer must draw sample by
  // sample is one no figure comes near in another (TileRenderer's still tiles): both give the
  // same bytes, the image's and the shadow film's the filter reads.
  struct {
    scene::Scene scene = scene::loadScene("scenes/bank.json");
    AnimationClip clip;
  } synthetic;
  const auto glb = test::scratchDir("render-layer-spans") / "animation.glb";
  test::writeSyntheticClip(glb, {6, 30, "synthetic-step", 60, 0.4});
  synthetic.clip = AnimationClip::load(glb);
  const direction::ShotList shots = direction::readShots(glb.parent_path() / "shots.json");
  const FrameSettings s = settingsFor(synthetic.scene, 96, 54, 4);
  const int64_t last = synthetic.clip.frameCount - 1;
  // One layer for the whole clip, and layers squeezed by a budget into shorter spans.
  ClipFrames whole(synthetic.scene, synthetic.clip, shots, s, 0, last);
  std::vector<Image> reference;
  for (int64_t f = 0; f <= last; ++f) reference.push_back(whole.render(f));
  REQUIRE(whole.layersBuilt() == 1);
  const size_t records = whole.layer()->bytes() - SetLayer::fixedBytesFor(s);
  // A budget that every frame's records fit alone, but not the whole clip's.
  size_t frameRecords = 0;
  for (int64_t f = 0; f <= last; ++f) {
    ClipFrames one(synthetic.scene, synthetic.clip, shots, s, f, f);
    one.render(f);
    frameRecords = std::max(frameRecords, one.layer()->bytes() - SetLayer::fixedBytesFor(s));
  }
  INFO("records: " << records << " bytes for the clip, at most " << frameRecords << " for a frame");
  REQUIRE(frameRecords < records);
  ClipFrames squeezed(synthetic.scene, synthetic.clip, shots, s, 0, last, true, SetLayer::fixedBytesFor(s) + frameRecords);
  for (int64_t f = 0; f <= last; ++f) CHECK(squeezed.render(f).rgb == reference[static_cast<size_t>(f)].rgb);
  CHECK(squeezed.layersBuilt() > 2);  // the whole clip did not fit, then shorter spans did
  CHECK(squeezed.layer() != nullptr);
  // Chunks, each with its own layer for its frames only.
  for (const int64_t cut : {int64_t{1}, int64_t{3}}) {
    ClipFrames head(synthetic.scene, synthetic.clip, shots, s, 0, cut - 1),
        tail(synthetic.scene, synthetic.clip, shots, s, cut, last);
    for (int64_t f = 0; f <= last; ++f) {
      const Image image = f < cut ? head.render(f) : tail.render(f);
      CHECK(image.rgb == reference[static_cast<size_t>(f)].rgb);
    }
  }
}
