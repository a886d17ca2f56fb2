#include <malloc.h>

#include <fmt/core.h>

#include "cli/stage_context.h"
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

// Reads animation.glb from the run folder and writes frames/NNNNN.png (docs/render.md).
void stageRender(const StageContext& ctx) {
  keepFreedMemory();
  render::RenderJob job;
  job.scene = &ctx.scene;
  job.animation = ctx.outDir / "animation.glb";
  job.framesDir = ctx.outDir / "frames";
  job.width = ctx.preview ? 640 : ctx.scene.render.width;
  job.height = ctx.preview ? 360 : ctx.scene.render.height;
  job.spp = ctx.preview ? 1 : ctx.scene.render.spp;
  if (ctx.resolution) std::tie(job.width, job.height) = *ctx.resolution;
  if (ctx.spp) job.spp = *ctx.spp;
  job.frames = ctx.frames;
  job.threads = ctx.threads;
  job.quiet = ctx.quiet;
  job.onFrame = ctx.frameSink;
  const render::RenderReport r = render::renderAnimation(job);
  if (!ctx.quiet)
    fmt::print(stderr, "render: {} frames rendered, {} already done, {:.1f} s ({}x{}, {} spp)\n", r.rendered,
               r.skipped, r.seconds, job.width, job.height, job.spp);
}

}  // namespace animconv::cli
