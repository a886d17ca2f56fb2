#include <malloc.h>

#include <fmt/core.h>

#include <chrono>
#include <memory>

#include "cli/child_stage.h"
#include "cli/stage_context.h"
#include "core/error.h"
#include "core/json_io.h"
#include "render/plate_pass.h"
#include "render/render_animation.h"
#include "video/frame_stream.h"

namespace animconv::cli {

// Each frame allocates and frees some megabytes (the film, its bytes, the PNG). glibc would
// hand them back to the kernel and fault them in again, zeroed, for the next frame: about 5 %
// of a preview frame. Keeping freed memory in the heap spares that. (The video encoders keep
// theirs too, in their own process: video/h264_encoder.cpp.)
void keepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

namespace {

// render --report: what the render did and what it paid before its first frame, for the
// farm's per-task figures (docs/farm.md).
// segmentEncoderSeconds: the wait, after the last frame, for the encoder of the video
// segments (--encode-segments) to finish.
void writeRenderReport(const std::filesystem::path& path, const render::RenderReport& r, double encoderWait) {
  writeJsonAtomic(path, Json{{"rendered", r.rendered},
                             {"skipped", r.skipped},
                             {"seconds", r.seconds},
                             {"clipLoadSeconds", r.clipLoadSeconds},
                             {"sceneBuildSeconds", r.sceneBuildSeconds},
                             {"setLayerSeconds", r.setLayerSeconds},
                             {"setLayers", r.layerBuilds},
                             {"stillPlatesReused", r.platesReused},
                             {"stillPlatesRead", r.platesRead},
                             {"stillPlatesTraced", r.platesTraced},
                             {"updateSeconds", r.updateSeconds},
                             {"segmentEncoderSeconds", encoderWait}});
}

// render --plates-only --report: the plates made and found, under the names a render's report
// gives them.
void writePlatePassReport(const std::filesystem::path& path, const render::PlatePassReport& r) {
  writeJsonAtomic(path, Json{{"platesOnly", true},
                             {"rendered", 0},
                             {"stillPlatesTraced", r.traced},
                             {"stillPlatesExisted", r.existed},
                             {"seconds", r.seconds}});
}

// render --plates-only: the still plates of the shots of --frames, and no frame.
void makePlates(const StageContext& ctx, const render::RenderJob& job) {
  if (ctx.encodeSegmentsOf)
    throw InputError("render --plates-only draws no frame: --encode-segments has nothing to encode");
  render::PlateShare share;
  if (ctx.plateShare) share = {ctx.plateShare->first, ctx.plateShare->second};
  const render::PlatePassReport r = render::makeStillPlates(job, share);
  if (!ctx.quiet)
    fmt::print(stderr, "render: {} still plates traced, {} already in plates/, {:.1f} s ({}x{}, {} spp)\n", r.traced,
               r.existed, r.seconds, job.width, job.height, job.spp);
  if (!ctx.renderReport.empty()) writePlatePassReport(ctx.renderReport, r);
}

// render --encode-segments: the mux child that encodes the video segments of the clip that
// lie within this render's frames, from the frames as they are drawn (a fresh process, as
// run's mux is: cli/child_stage.h).
std::unique_ptr<ChildStage> startSegmentEncoder(const StageContext& ctx, const render::RenderSize& size,
                                                std::pair<int64_t, int64_t> within) {
  const auto range = [](std::pair<int64_t, int64_t> r) { return fmt::format("{}:{}", r.first, r.second); };
  std::vector<std::string> args{"mux", ctx.scenePath.string(), "--out", ctx.outDir.string(),
                                "--frames", range(*ctx.encodeSegmentsOf), "--segments-within", range(within),
                                "--resolution", fmt::format("{}x{}", size.width, size.height),
                                "--spp", std::to_string(size.spp), "--frames-from-stdin", "--quiet"};
  if (ctx.preview) args.push_back("--preview");
  return std::make_unique<ChildStage>(args);
}

}  // namespace

// Reads animation.glb and shots.json from the run folder and writes frames/NNNNN.png (docs/render.md),
// or with --plates-only the still plates alone.
void stageRender(const StageContext& ctx) {
  keepFreedMemory();
  const render::RenderSize size = renderSizeOf(ctx);
  render::RenderJob job(size);
  job.scene = &ctx.scene;
  job.animation = ctx.outDir / "animation.glb";
  job.shots = ctx.outDir / "shots.json";
  job.framesDir = ctx.outDir / "frames";
  job.frames = ctx.frames;
  job.layerFrames = ctx.layerFrames;
  job.threads = ctx.threads;
  job.quiet = ctx.quiet;
  job.onFrame = ctx.frameSink;
  if (ctx.platesOnly) return makePlates(ctx, job);
  if (ctx.plateShare) throw InputError("render --plate-share: a share of the still plates is traced with --plates-only");
  std::unique_ptr<ChildStage> encoder;
  if (ctx.encodeSegmentsOf) {
    const auto within = ctx.frames.value_or(*ctx.encodeSegmentsOf);
    encoder = startSegmentEncoder(ctx, size, within);
    job.onFrame = [&encoder](int64_t f, const std::vector<uint8_t>* rgb, int width, int height) {
      video::writeStreamedFrame(encoder->input(), f, rgb ? rgb->data() : nullptr, width, height);
    };
  }
  const render::RenderReport r = render::renderAnimation(job);
  double encoderWait = 0;
  if (encoder) {
    const auto waitStart = std::chrono::steady_clock::now();
    if (const int code = encoder->finish(); code != 0)
      throw Error(fmt::format("the encoder of the video segments (animconv mux --segments-within) failed with exit {}",
                              code));
    encoderWait = std::chrono::duration<double>(std::chrono::steady_clock::now() - waitStart).count();
  }
  if (!ctx.quiet)
    fmt::print(stderr, "render: {} frames rendered, {} already done, {:.1f} s ({}x{}, {} spp)\n", r.rendered,
               r.skipped, r.seconds, job.width, job.height, job.spp);
  if (!ctx.renderReport.empty()) writeRenderReport(ctx.renderReport, r, encoderWait);
}

}  // namespace animconv::cli
