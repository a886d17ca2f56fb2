// animconv-quality-bench: the grain of a few frames against the cost of drawing them
// (scripts/bench.d/65-quality). Each frame is rendered at each sample count as `animconv
// render` draws it in a clip (render/clip_frames.h: the set layer built once for the whole
// clip, then the frame), written as the PNG a render writes, and compared with the same
// frame at a reference sample count: the RMS error of the 8-bit images (as `idiff -a`
// prints it), and the seconds per frame, the best of a few runs in wall and CPU time. The set
// layer's one-off build is printed apart, and spread over the clip's frames.
#include <tbb/task_arena.h>

#include <time.h>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"
#include "direction/direct.h"
#include "render/animation_clip.h"
#include "render/clip_frames.h"
#include "render/frame_key.h"
#include "render/image_io.h"
#include "render/scene_export.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::render;

namespace {

double cpuNow() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Timing {
  double wall = 1e30, cpu = 1e30;
};

std::vector<int> parseList(const std::string& text) {
  std::vector<int> out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    out.push_back(std::stoi(text.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

std::filesystem::path framePng(const std::filesystem::path& dir, int spp, int64_t frame) {
  return dir / fmt::format("{}spp", spp) / fmt::format("{:05d}.png", frame);
}

// Renders `frames` at `spp` into dir/<spp>spp/, each `repeat` times; the best timing per frame.
std::map<int64_t, Timing> renderAt(const scene::Scene& sc, const AnimationClip& clip, const direction::ShotList& shots,
                                   FrameSettings s,
                                   const std::vector<int64_t>& frames, int repeat, const std::filesystem::path& dir,
                                   double& layerSeconds) {
  ClipFrames clipFrames(sc, clip, shots, s, 0, clip.frameCount - 1);
  std::map<int64_t, Timing> best;
  for (const int64_t f : frames) {
    const Image image = clipFrames.render(f);  // the first builds the clip's set layer
    std::filesystem::create_directories(framePng(dir, s.spp, f).parent_path());
    writePng(framePng(dir, s.spp, f), image.width, image.height, toSrgb8(image), {});
    for (int r = 0; r < repeat; ++r) {
      const double w = wallNow(), c = cpuNow();
      clipFrames.render(f);
      Timing& t = best[f];
      t.wall = std::min(t.wall, wallNow() - w), t.cpu = std::min(t.cpu, cpuNow() - c);
    }
  }
  layerSeconds = clipFrames.layerSeconds();
  return best;
}

double rmsError(const std::filesystem::path& a, const std::filesystem::path& b) {
  OIIO::ImageBuf x(a.string()), y(b.string());
  const auto cmp = OIIO::ImageBufAlgo::compare(x, y, 1.0f, 1.0f);
  if (cmp.error) throw Error(fmt::format("cannot compare {} with {}", a.string(), b.string()));
  return cmp.rms_error;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The grain of frames against their cost (scripts/bench.d/65-quality)"};
  std::string scenePath, animation, out, frameList = "103,491,754", size = "640x360", sppList = "1,4,16";
  int reference = 1024, threads = 2, repeat = 3;
  bool skipReference = false;
  std::string exportDir;
  app.add_option("scene", scenePath, "The scene file")->required();
  app.add_option("animation", animation, "Its animation.glb")->required();
  app.add_option("out", out, "Where the frames go (<spp>spp/NNNNN.png)")->required();
  app.add_option("--frames", frameList, "Frames to render, comma separated");
  app.add_option("--size", size, "WIDTHxHEIGHT");
  app.add_option("--spp", sppList, "Sample counts, comma separated");
  app.add_option("--reference", reference, "The reference's samples per pixel");
  app.add_flag("--keep-reference", skipReference, "Reuse the reference frames already in OUT");
  app.add_option("--threads", threads, "Worker threads");
  app.add_option("--repeat", repeat, "Timed runs per frame (the best counts)");
  app.add_option("--export", exportDir,
                 "Also write each frame's posed scene (NNNNN.obj, .mtl) and camera.json there, for Blender");
  CLI11_PARSE(app, argc, argv);
  try {
    const scene::Scene sc = scene::loadScene(scenePath);
    const AnimationClip clip = AnimationClip::load(animation);
    // The default two-shot, whatever the scene's direction, as animconv-render-bench films it.
    const direction::ShotList shots = direction::fixedShots(sc, direction::FigureTrack::load(animation));
    int width = 0, height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2) throw InputError("--size: expected WIDTHxHEIGHT");
    std::vector<int64_t> frames;
    for (const int f : parseList(frameList)) frames.push_back(std::min<int64_t>(f, clip.frameCount - 1));
    std::sort(frames.begin(), frames.end());
    tbb::task_arena arena(threads);
    arena.execute([&] {
      if (!exportDir.empty()) {
        const FrameSettings s = frameSettingsFor(sc, width, height, 1);
        ClipFrames posed(sc, clip, shots, s, 0, clip.frameCount - 1, false);
        std::filesystem::create_directories(exportDir);
        writeCameraAndLights(posed.camera(), posed.lights(), std::filesystem::path(exportDir) / "camera.json");
        for (const int64_t f : frames) {
          posed.world().update(clip.pose(f));
          writeSceneObj(posed.world(), std::filesystem::path(exportDir) / fmt::format("{:05d}", f));
        }
      }
      if (!skipReference || !std::filesystem::exists(framePng(out, reference, frames.back()))) {
        double layer = 0;
        renderAt(sc, clip, shots, frameSettingsFor(sc, width, height, reference), frames, 0, out, layer);
      }
      // As animconv render draws its frames, at each sample count.
      for (const int spp : parseList(sppList)) {
        const FrameSettings s = frameSettingsFor(sc, width, height, spp);
        double layer = 0;
        const auto timing = renderAt(sc, clip, shots, s, frames, repeat, out, layer);
        for (const int64_t f : frames) {
          const double rms = rmsError(framePng(out, spp, f), framePng(out, reference, f));
          std::printf("quality frame %lld %dx%d %d spp: rms %.5f against %d spp; %.4f s wall, %.4f CPU-s per frame\n",
                      static_cast<long long>(f), s.width, s.height, spp, rms, reference, timing.at(f).wall,
                      timing.at(f).cpu);
        }
        std::printf("quality set layer %dx%d %d spp: built once in %.3f s, %.4f s per frame of the %lld-frame clip\n",
                    s.width, s.height, spp, layer, layer / static_cast<double>(clip.frameCount),
                    static_cast<long long>(clip.frameCount));
        std::fflush(stdout);
      }
    });
  } catch (const Error& e) {
    std::fprintf(stderr, "animconv-quality-bench: %s\n", e.what());
    return e.isInputError() ? 2 : 1;
  }
  return 0;
}
