#include "cli/options.h"

#include "core/command_line.h"
#include "core/progress.h"

namespace animconv::cli {

StageContext makeContext(const Options& o) {
  StageContext ctx;
  ctx.scene = scene::loadScene(o.scenePath);
  ctx.scenePath = o.scenePath;
  ctx.outDir = o.outDir.empty() ? std::filesystem::path("render") / ctx.scene.name
                                : std::filesystem::path(o.outDir);
  static_cast<StageSwitches&>(ctx) = o;
  if (!o.resolution.empty()) ctx.resolution = parseResolution(o.resolution);
  if (o.spp > 0) ctx.spp = o.spp;
  if (!o.frames.empty()) ctx.frames = parseFrameRange(o.frames);
  if (!o.layerFrames.empty()) ctx.layerFrames = parseFrameRange(o.layerFrames, "--set-layer-frames");
  if (!o.plateShare.empty()) ctx.plateShare = parseShare(o.plateShare, "--plate-share");
  if (!o.encodeSegmentsOf.empty()) ctx.encodeSegmentsOf = parseFrameRange(o.encodeSegmentsOf, "--encode-segments");
  if (!o.segmentsWithin.empty()) ctx.segmentsWithin = parseFrameRange(o.segmentsWithin, "--segments-within");
  if (o.camera == "fixed") ctx.scene.stage.camera = scene::Camera{};  // the default two-shot
  if (o.camera == "auto") ctx.scene.stage.camera.direction = scene::CameraDirection::Auto;
  ProgressReporter::setQuietByDefault(o.quiet);
  return ctx;
}

}  // namespace animconv::cli
