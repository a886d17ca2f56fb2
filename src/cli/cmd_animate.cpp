#include "behavior/score.h"
#include "cli/stage_context.h"
#include "core/atomic_file.h"
#include "core/model_files.h"
#include "motion/animate.h"
#include "motion/handshapes.h"

namespace animconv::cli {

// Reads score.json, writes animation.glb (both figures, every frame; docs/motion.md).
void stageAnimate(const StageContext& ctx) {
  // The handshapes score.json may name are those of models/handshapes.json.
  const motion::HandshapeLibrary library = motion::HandshapeLibrary::load(findModelFile(ctx.scene.file, "handshapes.json"));
  std::vector<std::string> handshapes;
  for (const auto& [name, angles] : library.shapes()) handshapes.push_back(name);
  const behavior::Score score = behavior::readScore(ctx.outDir / "score.json", &ctx.scene, &handshapes);
  motion::AnimateOptions options;
  options.quiet = ctx.quiet;
  const motion::AnimateResult result = motion::animate(ctx.scene, score, options);
  writeFileAtomic(ctx.outDir / "animation.glb", result.glb);
}

}  // namespace animconv::cli
