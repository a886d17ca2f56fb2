#include <fmt/core.h>

#include "cli/stage_context.h"
#include "render/render_animation.h"

namespace animconv::cli {

// Reads animation.glb from the run folder and writes frames/NNNNN.png (docs/render.md).
void stageRender(const StageContext& ctx) {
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
