// animconv mux: frames/NNNNN.png + speech.wav -> <scene>.mp4, with <scene>.srt and score.png
// beside it (docs/video.md).
#include <fmt/core.h>

#include <future>

#include "behavior/score.h"
#include "cli/stage_context.h"
#include "direction/shots.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/animation_clip.h"
#include "render/frame_files.h"
#include "render/frame_key.h"
#include "render/plate_files.h"
#include "speech/timeline.h"
#include "video/clip.h"
#include "video/mux.h"
#include "video/score_picture.h"
#include "video/subtitles.h"

namespace animconv::cli {

namespace fs = std::filesystem;

void stageMux(const StageContext& ctx) {
  const speech::Timeline timeline = speech::readTimeline(ctx.outDir / "speech.json", &ctx.scene);
  const behavior::Score score = behavior::readScore(ctx.outDir / "score.json", &ctx.scene);
  const video::ClipRange clip = video::clipRange(timeline.duration, ctx.scene.render.fps, ctx.frames);
  // The score's picture needs nothing of the frames: it is drawn while they are checked and
  // joined.
  std::future<void> scorePicture;
  // A mux of its own, not the encoder beside a render (--segments-within) nor a run's
  // (--frames-from-stdin): it reads the frames from disk, and holds the run folder alone.
  const bool ownProcess = !ctx.segmentsWithin && !ctx.framesFromStdin;
  if (!ctx.segmentsWithin)
    scorePicture = std::async(std::launch::async, [&ctx, &score, &timeline] {
      // The camera's row when the clip was directed (a run folder from before has no shots.json).
      std::optional<direction::ShotList> shots;
      if (fs::exists(ctx.outDir / "shots.json")) shots = direction::readShots(ctx.outDir / "shots.json", &ctx.scene);
      video::writeScorePicture(ctx.outDir / "score.png", video::layoutScore(score, timeline, shots ? &*shots : nullptr));
    });

  // What the frames show at the render size, each with its shot's camera: the key of the
  // video segments, and of every frame with --verify-frames.
  std::optional<render::FrameKeys> keys;
  const fs::path animation = ctx.outDir / "animation.glb", shotsFile = ctx.outDir / "shots.json";
  if (fs::exists(animation) && fs::exists(shotsFile)) {
    const render::RenderSize size = renderSizeOf(ctx);
    keys.emplace(render::AnimationClip::hashOf(animation), ctx.scene, size.width, size.height, size.spp,
                 direction::readShots(shotsFile, &ctx.scene));
  }
  const auto requireKeys = [&] {
    if (!fs::exists(animation)) throw InputError(animation.string() + ": missing (run 'animconv animate' first)");
    if (!keys) throw InputError(shotsFile.string() + ": missing (run 'animconv direct' first)");
  };
  if (ctx.verifyFrames && !ctx.framesFromStdin) {
    // Every frame must be there and be this animation's at these settings: a chunked render
    // leaves no gap, and a frame of an earlier animation or size is never encoded.
    requireKeys();
    render::requireFrames(ctx.outDir / "frames", clip.first, clip.last, *keys);
  }
  if (ctx.segmentsWithin) requireKeys();
  // Alone in the run folder (core/run_folder_lock.h), after the renders: what a killed render
  // left of a plate it was writing goes (farm tasks write plates when there is no plates
  // array, docs/farm.md).
  if (ownProcess) render::PlateFiles(ctx.outDir / "frames").removeTemporaries();

  video::MuxRequest request;
  request.framesDir = ctx.outDir / "frames";
  request.wav = ctx.outDir / timeline.wav;
  request.output = ctx.outDir / (ctx.scene.name + ".mp4");
  request.clip = clip;
  request.crf = ctx.scene.render.crf;
  // A preview is for looking, soon: libx264's "superfast" encodes it several times faster
  // than "medium" for a slightly larger file at the same quality.
  request.preset = ctx.preview ? "superfast" : "medium";
  if (ctx.framesFromStdin) request.streamFd = 0;
  request.quiet = ctx.quiet;
  request.segmentsDir = ctx.outDir / "segments";
  if (keys) request.framesKey = keys->clipKey();
  request.segmentsWithin = ctx.segmentsWithin;
  if (keys)
    request.frameIsCurrent = [&](int64_t f) {
      return render::frameMismatch(render::framePath(request.framesDir, f), keys->at(f)).empty();
    };
  const video::MuxResult result = video::muxClip(request);
  if (ctx.segmentsWithin) {
    if (!ctx.quiet)
      fmt::print(stderr,
                 "mux: {} video segments encoded into {}, {} there already, {} shared left to the chunk beside\n",
                 result.segmentsEncoded, request.segmentsDir.string(), result.segmentsJoined, result.segmentsLeft);
    return;
  }
  if (!ctx.quiet)
    fmt::print(stderr, "mux: {} video segments joined from {}, {} encoded here\n", result.segmentsJoined,
               request.segmentsDir.string(), result.segmentsEncoded);

  writeFileAtomic(ctx.outDir / (ctx.scene.name + ".srt"),
                  video::srtText(video::subtitleCues(timeline), clip.start(), clip.end()));
  scorePicture.get();

  // Only after the MP4 is complete: until then the frames are what a resumed run starts from.
  if (ctx.discardFrames) {
    fs::remove_all(request.framesDir);
    fs::remove_all(request.segmentsDir);
  }
}

}  // namespace animconv::cli
