// animconv-render-bench: on one frame of an animation, in one run, the raw Embree limit
// (rays per second of bare rtcIntersect/rtcOccluded, as streams or one by one, the fastest mix,
// on the frame's scene with the very rays the renderer traced, no shading), the renderer's own
// rays per second and their ratio, seconds per frame and the share of it spent updating the
// scene. scripts/bench.d/60-render.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"
#include "render/animation_clip.h"
#include "render/camera.h"
#include "render/image_io.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/ray_packets.h"
#include "render/render_scene.h"
#include "render/set_builder.h"
#include "render/set_layer.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::render;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of every thread of the process: on a shared machine the ratios are taken on
// CPU time, which other processes do not inflate; wall time is printed beside it.
double cpuNow() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall = 0, cpu = 0;
};

template <typename F>
Timing timed(F&& f) {
  const auto w = Clock::now();
  const double c = cpuNow();
  f();
  return {since(w), cpuNow() - c};
}

// Bare Embree on a batch of logged rays, in chunks of a tile's size, over the same threads.
// How a measurement sends rays to Embree: film rays, occlusion rays as streams or one by one.
using Occlusion = FrameSettings::OcclusionRays;
struct RayMix {
  bool primaryStreams;
  Occlusion occlusion;
  const char* name;
};
constexpr RayMix kMixes[] = {{true, Occlusion::Packets, "stream+packets"},
                             {true, Occlusion::OneByOne, "stream+single"},
                             {true, Occlusion::Stream, "streams"},
                             {false, Occlusion::OneByOne, "single rays"}};

Timing traceRaw(const RenderScene& scene, const RayLog& log, RayMix mix) {
  const size_t chunk = 1024;
  std::vector<RTCRayHit> primary(log.primary.size());
  for (size_t i = 0; i < primary.size(); ++i) {
    primary[i].ray = log.primary[i];
    primary[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
    primary[i].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  std::vector<RTCRay> occlusion = log.occlusion;
  return timed([&] {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, (primary.size() + chunk - 1) / chunk, 1), [&](auto r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (size_t c = r.begin(); c != r.end(); ++c) {
      const size_t b = c * chunk, n = std::min(chunk, primary.size() - b);
      if (mix.primaryStreams) rtcIntersect1M(scene.scene(), &ctx, &primary[b], static_cast<unsigned>(n), sizeof(RTCRayHit));
      else for (size_t i = b; i < b + n; ++i) rtcIntersect1(scene.scene(), &ctx, &primary[i]);
    }
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, (occlusion.size() + chunk - 1) / chunk, 1), [&](auto r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (size_t c = r.begin(); c != r.end(); ++c) {
      const size_t b = c * chunk, n = std::min(chunk, occlusion.size() - b);
      if (mix.occlusion == Occlusion::Stream)
        rtcOccluded1M(scene.scene(), &ctx, &occlusion[b], static_cast<unsigned>(n), sizeof(RTCRay));
      else
        occludePackets(scene.scene(), ctx, &occlusion[b], n,
                       mix.occlusion == Occlusion::Packets ? nativePacketWidth(scene.device()) : 1);
    }
  });
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: animconv-render-bench SCENE ANIMATION.glb [FRAME|-1 [WIDTH HEIGHT SPP [THREADS]]]\n");
    return 2;
  }
  try {
    const scene::Scene sc = scene::loadScene(argv[1]);
    const AnimationClip clip = AnimationClip::load(argv[2]);
    FrameSettings s;
    const int64_t asked = argc > 3 ? std::atoll(argv[3]) : -1;  // -1: the middle of the clip
    const int64_t frame = asked >= 0 ? std::min<int64_t>(asked, clip.frameCount - 1) : clip.frameCount / 2;
    if (argc > 6) s.width = std::atoi(argv[4]), s.height = std::atoi(argv[5]), s.spp = std::atoi(argv[6]);
    const int threads = argc > 7 ? std::atoi(argv[7]) : 0;
    s.seed = sc.seed;
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
      auto t0 = Clock::now();
      RenderScene world(clip, buildSet(sc.stage));
      const double buildSeconds = since(t0);
      glm::vec3 lo, hi;
      world.figureBounds(clip.pose(0), lo, hi);
      const CameraRig camera = cameraFor(sc, hi.y, static_cast<float>(s.width) / static_cast<float>(s.height));
      const LightRig lights = lightsFor(sc);

      // For a profiler: ANIMCONV_BENCH_REPEAT=N renders the frame N times (with the set layer
      // if ANIMCONV_BENCH_LAYER is set), prints CPU-s per frame and stops.
      if (const char* repeat = std::getenv("ANIMCONV_BENCH_REPEAT")) {
        world.update(clip.pose(frame));
        std::unique_ptr<SetLayer> layer;
        if (std::getenv("ANIMCONV_BENCH_LAYER"))
          layer = std::make_unique<SetLayer>(world, camera, lights, s, world.figureSpace(clip, 0, clip.frameCount - 1));
        renderFrame(world, camera, lights, s, frame, nullptr, nullptr, layer.get());
        const int n = std::max(1, std::atoi(repeat));
        const Timing t = timed([&] {
          for (int i = 0; i < n; ++i) renderFrame(world, camera, lights, s, frame, nullptr, nullptr, layer.get());
        });
        std::printf("render repeated: %.4f CPU-s per frame over %d frames\n", t.cpu / n, n);
        return;
      }
      // The scene update, averaged over the frames before the measured one.
      const int updates = static_cast<int>(std::min<int64_t>(10, frame + 1));
      Timing update = timed([&] {
        for (int64_t f = frame - updates + 1; f <= frame; ++f) world.update(clip.pose(f));
      });
      update.cpu /= updates, update.wall /= updates;

      RayLog log;
      renderFrame(world, camera, lights, s, frame, nullptr, &log);  // warm up and record the rays
      // Each mix twice, the faster kept: one sample of a shared machine is noisy.
      auto faster = [](Timing x, Timing y) { return x.cpu <= y.cpu ? x : y; };
      std::vector<Timing> renderer, rawMix;
      uint64_t rays = 0;
      for (const RayMix& mix : kMixes) {
        s.primaryStreams = mix.primaryStreams, s.occlusionRays = mix.occlusion;
        Timing t{1e30, 1e30};
        for (int run = 0; run < 2; ++run) {
          RayCounts counts;
          t = faster(t, timed([&] {
            world.update(clip.pose(frame));
            renderFrame(world, camera, lights, s, frame, &counts);
          }));
          rays = counts.total();
        }
        renderer.push_back(t);
        rawMix.push_back(faster(traceRaw(world, log, mix), traceRaw(world, log, mix)));
      }
      // The renderer as `animconv render` runs it (the first mix) against the fastest bare Embree.
      const Timing best = renderer[0];
      Timing raw = rawMix[0];
      for (const Timing& t : rawMix) raw = faster(raw, t);
      s.primaryStreams = kMixes[0].primaryStreams, s.occlusionRays = kMixes[0].occlusion;
      // What `animconv render` does per frame: the set traced once for the clip, then only
      // the figures each frame (render/set_layer.h).
      std::unique_ptr<SetLayer> layer;
      // Built for the whole clip, as `animconv render` builds it.
      const std::vector<Box> figureSpace = world.figureSpace(clip, 0, clip.frameCount - 1);
      const Timing layerBuild = timed([&] { layer = std::make_unique<SetLayer>(world, camera, lights, s, figureSpace); });
      RayCounts layerCounts;
      const Timing layered = timed([&] {
        world.update(clip.pose(frame));
        renderFrame(world, camera, lights, s, frame, &layerCounts, nullptr, layer.get());
      });
      const auto total = static_cast<double>(log.primary.size() + log.occlusion.size());
      const auto traced = static_cast<double>(rays);
      if (const char* image = std::getenv("ANIMCONV_BENCH_IMAGE")) {  // keep the measured frame to look at
        writeImage(image, renderFrame(world, camera, lights, s, frame), {});
      }
      if (const char* px = std::getenv("ANIMCONV_BENCH_PROBE")) {  // what the pixel "x,y" sees
        int x = 0, y = 0;
        std::sscanf(px, "%d,%d", &x, &y);
        RTCRayHit rh{};
        const glm::vec3 d = camera.direction((x + 0.5f) / s.width, (y + 0.5f) / s.height);
        rh.ray.org_x = camera.eye.x, rh.ray.org_y = camera.eye.y, rh.ray.org_z = camera.eye.z;
        rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z, rh.ray.tfar = 1e30f, rh.ray.mask = ~0u;
        rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcIntersect1(world.scene(), &ctx, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
          const SurfaceHit h = world.surface(rh);
          std::printf("probe %d,%d: instance %u geometry %u %s p=(%.3f %.3f %.3f) n=(%.2f %.2f %.2f) ng=(%.2f %.2f %.2f)\n", x, y,
                      rh.hit.instID[0], rh.hit.geomID, h.material->name.c_str(), h.position.x, h.position.y,
                      h.position.z, h.normal.x, h.normal.y, h.normal.z, h.geometric.x, h.geometric.y, h.geometric.z);
        }
      }
      std::printf("render frame: %lld of %lld at %dx%d, %d spp, %zu instances, %zu morphing meshes, %d threads\n",
                  static_cast<long long>(frame), static_cast<long long>(clip.frameCount), s.width, s.height, s.spp,
                  world.instanceCount(), world.morphMeshCount(), arena.max_concurrency());
      std::printf("render scene build (once): %.3f s\n", buildSeconds);
      std::printf("render rays per frame: %.0f rays\n", total);
      auto perMix = [&](const std::vector<Timing>& t, double count) {
        std::string out;
        for (size_t i = 0; i < t.size(); ++i)
          out += std::string(i ? ", " : "") + kMixes[i].name + " " + fmt::format("{:.2f}", count / t[i].cpu / 1e6);
        return out;
      };
      std::printf("render raw embree limit: %.2f Mrays/s per CPU-second, the fastest of (%s; wall %.2f Mrays/s)\n",
                  total / raw.cpu / 1e6, perMix(rawMix, total).c_str(), total / raw.wall / 1e6);
      std::printf("render renderer rays/s: %.2f Mrays/s per CPU-second as it runs, %s (%s; wall %.2f Mrays/s)\n",
                  traced / best.cpu / 1e6, kMixes[0].name, perMix(renderer, traced).c_str(), traced / best.wall / 1e6);
      std::printf("render ratio to embree limit: %.2f (goal >= 0.7)\n", raw.cpu / best.cpu);
      std::printf("render seconds per frame: %.3f s wall, %.3f CPU-s\n", best.wall, best.cpu);
      std::printf("render scene update: %.4f CPU-s per frame, %.2f %% of a frame (goal < 5 %%)\n", update.cpu,
                  100.0 * update.cpu / best.cpu);
      std::printf("render set layer: built once in %.3f CPU-s (%.0f MiB, %.1f %% of samples keep rays); then %.3f "
                  "CPU-s per frame, %.0f rays (%.0f film, %.0f occlusion), %.2fx faster than the whole scene; scene "
                  "update %.2f %% of it\n",
                  layerBuild.cpu, static_cast<double>(layer->bytes()) / (1 << 20),
                  100.0 * static_cast<double>(layer->recordCount()) / (static_cast<double>(s.width) * s.height * s.spp),
                  layered.cpu,
                  static_cast<double>(layerCounts.total()), static_cast<double>(layerCounts.primary.load()),
                  static_cast<double>(layerCounts.occlusion.load()), best.cpu / layered.cpu, 100.0 * update.cpu / layered.cpu);
    });
  } catch (const Error& e) {
    std::fprintf(stderr, "animconv-render-bench: %s\n", e.what());
    return e.isInputError() ? 2 : 1;
  }
  return 0;
}
