// Occlusion packets (render/ray_packets.h): the same rays give the same answers one by one and
// in packets of 4, 8 and 16, a short last packet included, on the bank set with the synthetic
// figures in it.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstring>
#include <random>

#include "render/animation_clip.h"
#include "render/light_sampling.h"
#include "render/ray_packets.h"
#include "render/render_scene.h"
#include "synthetic_clip.h"

using namespace animconv;
using namespace animconv::render;

TEST_CASE("occlusion packets of every width answer as single rays do", "[render]") {
  test::SyntheticWorld synthetic("render-packets");
  const AnimationClip& clip = synthetic.clip;
  RenderScene& world = synthetic.world;
  world.update(clip.pose(3));
  glm::vec3 lo, hi;
  world.figureBounds(clip.pose(3), lo, hi);

  // Rays from points around the figures, in every direction, 1 to 3 m long: 1001 of them, so
  // no packet width divides the count.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<RTCRay> rays;
  for (int i = 0; i < 1001; ++i) {
    const glm::vec3 o = lo - glm::vec3(0.3f) + (hi - lo + glm::vec3(0.6f)) * glm::vec3(u(rng), u(rng), u(rng));
    glm::vec3 d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
    d = glm::normalize(d + glm::vec3(0, 0, 1e-3f));
    rays.push_back(makeRay(o, d, 1.0f + 2.0f * u(rng)));
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  std::vector<RTCRay> single = rays;
  occludePackets(world.scene(), ctx, single.data(), single.size(), 1);
  size_t blocked = 0;
  for (const RTCRay& r : single) blocked += r.tfar < 0.0f ? 1 : 0;
  CHECK(blocked > 100);                 // the rays do meet the figures and the set
  CHECK(blocked < single.size() - 100);  // and many pass
  for (const int width : {4, 8, 16}) {
    std::vector<RTCRay> packed = rays;
    occludePackets(world.scene(), ctx, packed.data(), packed.size(), width);
    size_t differ = 0;
    for (size_t i = 0; i < rays.size(); ++i) differ += (packed[i].tfar < 0.0f) != (single[i].tfar < 0.0f) ? 1 : 0;
    INFO("packets of " << width);
    CHECK(differ <= 2);  // a grazing ray may fall either way in another kernel, no more
    // A ray that is not blocked keeps its tfar.
    for (size_t i = 0; i < rays.size(); ++i)
      if (packed[i].tfar >= 0.0f) CHECK(packed[i].tfar == rays[i].tfar);
  }
  CHECK(nativePacketWidth(world.device()) >= 1);
}

TEST_CASE("occlusion rays loaded from lanes answer in every mode as single rays do", "[render]") {
  test::SyntheticWorld synthetic("render-packet-lanes");
  RenderScene& world = synthetic.world;
  world.update(synthetic.clip.pose(3));
  glm::vec3 lo, hi;
  world.figureBounds(synthetic.clip.pose(3), lo, hi);

  // 1001 rays from points around the figures, 2 m long, as a tile's loops leave them.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const size_t count = 1001;
  std::vector<float> lanes(6 * count);
  const Vec3Lanes origin{&lanes[0], &lanes[count], &lanes[2 * count]};
  const Vec3Lanes dir{&lanes[3 * count], &lanes[4 * count], &lanes[5 * count]};
  std::vector<RTCRay> single;
  for (size_t j = 0; j < count; ++j) {
    origin.set(j, lo - glm::vec3(0.3f) + (hi - lo + glm::vec3(0.6f)) * glm::vec3(u(rng), u(rng), u(rng)));
    dir.set(j, glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f) + glm::vec3(0, 0, 1e-3f)));
    single.push_back(makeRay(origin[j], dir[j], 2.0f));
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  occludePackets(world.scene(), ctx, single.data(), single.size(), 1);
  size_t blocked = 0;
  for (const RTCRay& r : single) blocked += r.tfar < 0.0f ? 1 : 0;
  CHECK(blocked > 100);
  CHECK(blocked < count - 100);

  for (const int width : {1, 4, 8, 16})
    for (const OcclusionRays how : {OcclusionRays::Packets, OcclusionRays::OneByOne, OcclusionRays::Stream}) {
      INFO("width " << width << ", mode " << static_cast<int>(how));
      OcclusionPackets packets(width);
      // Loaded twice, shorter first: a reload must not keep the last batch's answers.
      packets.load(count / 2, origin, dir, 2.0f);
      packets.occlude(world.scene(), ctx, how);
      packets.load(count, origin, dir, 2.0f);
      std::vector<RTCRay> logged;
      packets.appendTo(logged);
      REQUIRE(logged.size() == count);
      size_t same = 0;
      for (size_t j = 0; j < count; ++j) same += std::memcmp(&logged[j], &single[j], offsetof(RTCRay, tfar)) == 0 ? 1 : 0;
      CHECK(same == count);  // the rays as single records are the rays that were loaded
      packets.occlude(world.scene(), ctx, how);
      std::vector<float> open(count, 0.0f);
      packets.countOpen(open.data());
      size_t differ = 0;
      for (size_t j = 0; j < count; ++j) {
        differ += packets.blocked(j) != (single[j].tfar < 0.0f) ? 1 : 0;
        differ += (open[j] == 1.0f) == packets.blocked(j) ? 1 : 0;
      }
      CHECK(differ <= 2);  // a grazing ray may fall either way in another kernel, no more
    }
}
