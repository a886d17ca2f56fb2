// animconv-render-bench: on one frame of an animation, in one run, the raw Embree limit
// (rays per second of bare rtcIntersect/rtcOccluded, as streams or one by one, the fastest mix,
// on the frame's scene with the very rays the renderer traced, no shading), the renderer's own
// rays per second and their ratio, seconds per frame and the share of it spent updating the
// scene. scripts/bench.d/60-render; --help lists the options.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "core/error.h"
#include "direction/direct.h"
#include "render/animation_clip.h"
#include "render/camera.h"
#include "render/frame_key.h"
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

// What the command line asks for.
struct BenchOptions {
  std::string scene, animation;
  int64_t frame = -1;        // -1: the middle of the clip
  std::string resolution = "1280x720";
  int width = 1280, height = 720, spp = 4, threads = 0;
  int repeat = 0;            // render the frame this many times, print CPU-s per frame, stop
  bool layer = false;        // with --repeat: through the set layer
  std::string image;         // keep the measured frame here
  std::string probe;         // "x,y": print what that pixel sees
};

// Parses argv into `o`; returns the exit code when the program should stop (help, error).
std::optional<int> parseOptions(int argc, char** argv, BenchOptions& o) {
  CLI::App app{"animconv-render-bench: raw Embree against the renderer on one frame of an animation"};
  app.add_option("scene", o.scene, "Scene file")->required();
  app.add_option("animation", o.animation, "animation.glb of that scene")->required();
  app.add_option("--frame", o.frame, "Frame to measure (default: the middle of the clip)");
  app.add_option("--resolution", o.resolution, "WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--spp", o.spp, "Samples per pixel")->capture_default_str()->check(CLI::Range(1, 1024));
  app.add_option("--threads", o.threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 256));
  app.add_option("--repeat", o.repeat, "For a profiler: render the frame N times, print CPU-s per frame, stop")
      ->check(CLI::PositiveNumber);
  app.add_flag("--layer", o.layer, "With --repeat: render through the set layer");
  app.add_option("--image", o.image, "Write the measured frame to this file");
  app.add_option("--probe", o.probe, "Print what pixel X,Y sees");
  try {
    app.parse(argc, argv);
    if (std::sscanf(o.resolution.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16)
      throw CLI::ValidationError("--resolution", "expected WIDTHxHEIGHT such as 1280x720, found " + o.resolution);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

// The frame rendered `repeat` times after one warm-up, for a profiler.
void repeatFrame(RenderScene& world, const AnimationClip& clip, const CameraRig& camera, const LightRig& lights,
                 const FrameSettings& s, int64_t frame, const BenchOptions& o) {
  world.update(clip.pose(frame));
  std::unique_ptr<SetLayer> layer;
  if (o.layer) layer = std::make_unique<SetLayer>(world, camera, lights, s, world.figureSpace(clip, 0, clip.frameCount - 1));
  renderFrame(world, camera, lights, s, frame, nullptr, nullptr, layer.get());
  const Timing t = timed([&] {
    for (int i = 0; i < o.repeat; ++i) renderFrame(world, camera, lights, s, frame, nullptr, nullptr, layer.get());
  });
  std::printf("render repeated: %.4f CPU-s per frame over %d frames\n", t.cpu / o.repeat, o.repeat);
}

Timing faster(Timing x, Timing y) { return x.cpu <= y.cpu ? x : y; }

// Every mix of ray calls, through the renderer and through bare Embree on the logged rays;
// each twice, the faster kept: one sample of a shared machine is noisy.
struct MixTimings {
  std::vector<Timing> renderer, raw;
  uint64_t rays = 0;          // what the renderer traced for the frame
};
MixTimings measureMixes(RenderScene& world, const AnimationClip& clip, const CameraRig& camera, const LightRig& lights,
                        FrameSettings s, int64_t frame, const RayLog& log) {
  MixTimings m;
  for (const RayMix& mix : kMixes) {
    s.primaryStreams = mix.primaryStreams, s.occlusionRays = mix.occlusion;
    Timing t{1e30, 1e30};
    for (int run = 0; run < 2; ++run) {
      RayCounts counts;
      t = faster(t, timed([&] {
        world.update(clip.pose(frame));
        renderFrame(world, camera, lights, s, frame, &counts);
      }));
      m.rays = counts.total();
    }
    m.renderer.push_back(t);
    m.raw.push_back(faster(traceRaw(world, log, mix), traceRaw(world, log, mix)));
  }
  return m;
}

// What `animconv render` does per frame: the set traced once for the clip (built for the
// whole clip, as the render builds it), then only the figures each frame.
struct LayerTimings {
  Timing build, onPlate, frame;
  size_t bytes = 0, records = 0;
  uint64_t rays = 0, film = 0, occlusion = 0;
};
LayerTimings measureSetLayer(RenderScene& world, const AnimationClip& clip, const CameraRig& camera,
                             const LightRig& lights, const FrameSettings& s, int64_t frame) {
  LayerTimings m;
  std::unique_ptr<SetLayer> layer;
  const std::vector<Box> figureSpace = world.figureSpace(clip, 0, clip.frameCount - 1);
  m.build = timed([&] { layer = std::make_unique<SetLayer>(world, camera, lights, s, figureSpace); });
  // Again on the plate the first left, as a cut back to the camera or a farm task builds it.
  m.onPlate = timed([&] { SetLayer(world, camera, lights, s, figureSpace, SIZE_MAX, layer->plate()); });
  RayCounts counts;
  m.frame = timed([&] {
    world.update(clip.pose(frame));
    renderFrame(world, camera, lights, s, frame, &counts, nullptr, layer.get());
  });
  m.bytes = layer->bytes();
  m.records = layer->recordCount();
  m.rays = counts.total(), m.film = counts.primary.load(), m.occlusion = counts.occlusion.load();
  return m;
}

// What the pixel "x,y" sees: the instance, geometry, material, point and normals it hits.
void probePixel(const RenderScene& world, const CameraRig& camera, const FrameSettings& s, const std::string& at) {
  int x = 0, y = 0;
  std::sscanf(at.c_str(), "%d,%d", &x, &y);
  RTCRayHit rh{};
  const glm::vec3 d = camera.direction((x + 0.5f) / s.width, (y + 0.5f) / s.height);
  rh.ray.org_x = camera.eye.x, rh.ray.org_y = camera.eye.y, rh.ray.org_z = camera.eye.z;
  rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z, rh.ray.tfar = 1e30f, rh.ray.mask = ~0u;
  rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(world.scene(), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
  const SurfaceHit h = world.surface(rh);
  std::printf("probe %d,%d: instance %u geometry %u %s p=(%.3f %.3f %.3f) n=(%.2f %.2f %.2f) ng=(%.2f %.2f %.2f)\n", x,
              y, rh.hit.instID[0], rh.hit.geomID, h.material->name.c_str(), h.position.x, h.position.y, h.position.z,
              h.normal.x, h.normal.y, h.normal.z, h.geometric.x, h.geometric.y, h.geometric.z);
}

// Mrays per CPU-second of each mix: "stream+packets 1.23, ...".
std::string perMix(const std::vector<Timing>& t, double count) {
  std::string out;
  for (size_t i = 0; i < t.size(); ++i)
    out += std::string(i ? ", " : "") + kMixes[i].name + " " + fmt::format("{:.2f}", count / t[i].cpu / 1e6);
  return out;
}

// The measurements of one frame; scripts/bench.d/60-render reads the first line's frame.
void measureFrame(RenderScene& world, const AnimationClip& clip, const CameraRig& camera, const LightRig& lights,
                  const FrameSettings& s, int64_t frame, double buildSeconds, int threads, const BenchOptions& o) {
  // The scene update, averaged over the frames before the measured one.
  const int updates = static_cast<int>(std::min<int64_t>(10, frame + 1));
  Timing update = timed([&] {
    for (int64_t f = frame - updates + 1; f <= frame; ++f) world.update(clip.pose(f));
  });
  update.cpu /= updates, update.wall /= updates;

  RayLog log;
  renderFrame(world, camera, lights, s, frame, nullptr, &log);  // warm up and record the rays
  const MixTimings mixes = measureMixes(world, clip, camera, lights, s, frame, log);
  // The renderer as `animconv render` runs it (the first mix) against the fastest bare Embree.
  const Timing best = mixes.renderer[0];
  Timing raw = mixes.raw[0];
  for (const Timing& t : mixes.raw) raw = faster(raw, t);
  const LayerTimings layer = measureSetLayer(world, clip, camera, lights, s, frame);
  const auto total = static_cast<double>(log.primary.size() + log.occlusion.size());
  const auto traced = static_cast<double>(mixes.rays);
  if (!o.image.empty()) writeImage(o.image, renderFrame(world, camera, lights, s, frame), {});
  if (!o.probe.empty()) probePixel(world, camera, s, o.probe);

  std::printf("render frame: %lld of %lld at %dx%d, %d spp, %zu instances, %zu morphing meshes, %d threads\n",
              static_cast<long long>(frame), static_cast<long long>(clip.frameCount), s.width, s.height, s.spp,
              world.instanceCount(), world.morphMeshCount(), threads);
  std::printf("render scene build (once): %.3f s\n", buildSeconds);
  std::printf("render rays per frame: %.0f rays\n", total);
  std::printf("render raw embree limit: %.2f Mrays/s per CPU-second, the fastest of (%s; wall %.2f Mrays/s)\n",
              total / raw.cpu / 1e6, perMix(mixes.raw, total).c_str(), total / raw.wall / 1e6);
  std::printf("render renderer rays/s: %.2f Mrays/s per CPU-second as it runs, %s (%s; wall %.2f Mrays/s)\n",
              traced / best.cpu / 1e6, kMixes[0].name, perMix(mixes.renderer, traced).c_str(), traced / best.wall / 1e6);
  std::printf("render ratio to embree limit: %.2f (goal >= 0.7)\n", raw.cpu / best.cpu);
  std::printf("render seconds per frame: %.3f s wall, %.3f CPU-s\n", best.wall, best.cpu);
  std::printf("render scene update: %.4f CPU-s per frame, %.2f %% of a frame (goal < 5 %%)\n", update.cpu,
              100.0 * update.cpu / best.cpu);
  std::printf("render set layer: built once in %.3f CPU-s (%.0f MiB, %.1f %% of samples keep rays; on its camera's "
              "plate %.3f CPU-s); then %.3f CPU-s per frame, %.0f rays (%.0f film, %.0f occlusion), %.2fx faster than "
              "the whole scene; scene update %.2f %% of it\n",
              layer.build.cpu, static_cast<double>(layer.bytes) / (1 << 20),
              100.0 * static_cast<double>(layer.records) / (static_cast<double>(s.width) * s.height * s.spp),
              layer.onPlate.cpu, layer.frame.cpu, static_cast<double>(layer.rays), static_cast<double>(layer.film),
              static_cast<double>(layer.occlusion), best.cpu / layer.frame.cpu, 100.0 * update.cpu / layer.frame.cpu);
  // The path `animconv render` takes: its rays (against the figures alone) per CPU-second of
  // the whole frame, shading and the shadow filter included, against bare Embree's rate.
  const double layerRate = static_cast<double>(layer.rays) / layer.frame.cpu;
  std::printf("render set-layer path rays/s: %.2f Mrays/s per CPU-second (%.2f M rays in %.3f CPU-s); ratio to "
              "embree limit: %.2f\n",
              layerRate / 1e6, static_cast<double>(layer.rays) / 1e6, layer.frame.cpu, layerRate / (total / raw.cpu));
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions o;
  if (const auto code = parseOptions(argc, argv, o)) return *code;
  try {
    const scene::Scene sc = scene::loadScene(o.scene);
    const AnimationClip clip = AnimationClip::load(o.animation);
    const int64_t frame = o.frame >= 0 ? std::min<int64_t>(o.frame, clip.frameCount - 1) : clip.frameCount / 2;
    const FrameSettings s = frameSettingsFor(sc, o.width, o.height, o.spp);  // as animconv render draws it
    tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      const auto t0 = Clock::now();
      RenderScene world(clip, buildSet(sc.stage));
      const double buildSeconds = since(t0);
      // The default two-shot, whatever the scene's direction, so the figures compare across runs.
      const direction::ShotList still = direction::fixedShots(sc, direction::FigureTrack::load(o.animation));
      const CameraRig camera = cameraOf(still.shots.front(), static_cast<float>(s.width) / static_cast<float>(s.height));
      const LightRig lights = lightsFor(sc);
      if (o.repeat > 0) return repeatFrame(world, clip, camera, lights, s, frame, o);
      measureFrame(world, clip, camera, lights, s, frame, buildSeconds, arena.max_concurrency(), o);
    });
  } catch (const Error& e) {
    std::fprintf(stderr, "animconv-render-bench: %s\n", e.what());
    return e.isInputError() ? 2 : 1;
  }
  return 0;
}
