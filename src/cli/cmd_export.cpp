#include <fmt/core.h>

#include "cli/stage_context.h"
#include "core/atomic_file.h"
#include "direction/shots.h"
#include "export/scene_glb.h"

namespace animconv::cli {

// Reads animation.glb and shots.json, writes scene.glb: the figures, the set, the lights and
// the cameras in one glTF file (docs/direction.md#the-whole-scene-in-gltf).
void stageExport(const StageContext& ctx) {
  const direction::ShotList shots = direction::readShots(ctx.outDir / "shots.json", &ctx.scene);
  writeFileAtomic(ctx.outDir / "scene.glb", gltf_export::buildSceneGlb(ctx.scene, ctx.outDir / "animation.glb", shots));
  if (!ctx.quiet) fmt::print(stderr, "export: {}\n", (ctx.outDir / "scene.glb").string());
}

}  // namespace animconv::cli
