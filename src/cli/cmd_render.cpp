#include <malloc.h>

#include <fmt/core.h>

#include "cli/stage_context.h"
#include "core/json_io.h"
#include "render/render_animation.h"

namespace animconv::cli {

// Each frame allocates and frees some megabytes (the film, its bytes, the PNG). glibc would
// hand them back to the kernel and fault them in again, zeroed, for the next frame: about 5 %
// of a preview frame. Keeping freed memory in the heap spares that. Only the render's
// process does this: the mux runs in a fresh process, where libx264 finds zeroed pages
// (docs/video.md, determinism).
void keepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

namespace {

// render --report: what the render did and what it paid before its first frame, for the
// farm's per-task figures (docs/farm.md).
void writeRenderReport(const std::filesystem::path& path, const render::RenderReport& r) {
  writeJsonAtomic(path, Json{{"rendered", r.rendered},
                             {"skipped", r.skipped},
                             {"seconds", r.seconds},
                             {"clipLoadSeconds", r.clipLoadSeconds},
                             {"sceneBuildSeconds", r.sceneBuildSeconds},
                             {"setLayerSeconds", r.setLayerSeconds},
                             {"updateSeconds", r.updateSeconds}});
}

}  // namespace

// Reads animation.glb from the run folder and writes frames/NNNNN.png (docs/render.md).
void stageRender(const StageContext& ctx) {
  keepFreedMemory();
  render::RenderJob job;
  job.scene = &ctx.scene;
  job.animation = ctx.outDir / "animation.glb";
  job.framesDir = ctx.outDir / "frames";
  const render::RenderSize size = renderSizeOf(ctx);
  job.width = size.width;
  job.height = size.height;
  job.spp = size.spp;
  job.frames = ctx.frames;
  job.layerFrames = ctx.layerFrames;
  job.threads = ctx.threads;
  job.quiet = ctx.quiet;
  job.onFrame = ctx.frameSink;
  const render::RenderReport r = render::renderAnimation(job);
  if (!ctx.quiet)
    fmt::print(stderr, "render: {} frames rendered, {} already done, {:.1f} s ({}x{}, {} spp)\n", r.rendered,
               r.skipped, r.seconds, job.width, job.height, job.spp);
  if (!ctx.renderReport.empty()) writeRenderReport(ctx.renderReport, r);
}

}  // namespace animconv::cli
