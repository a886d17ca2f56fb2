#include "cli/run_pipeline.h"

#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "cli/child_stage.h"
#include "cli/preflight.h"
#include "cli/run_report.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run_folder_lock.h"
#include "video/frame_stream.h"
#include "video/mp4_info.h"

namespace animconv::cli {
namespace {

// Render chunks share the run folder; every other stage has it alone (core/run_folder_lock.h).
// A farm task's `mux --segments-within` is part of its render (it encodes the chunk's video
// segments as the render draws the frames) and writes as a render does: each segment under a
// temporary name renamed when complete, the same bytes whichever process encodes it.
bool writesLikeRender(const StageInfo& stage, const StageContext& ctx) {
  const std::string name = stage.name;
  return name == "render" || (name == "mux" && ctx.segmentsWithin);
}

RunFolderLock::Mode lockModeOf(const StageInfo& stage, const StageContext& ctx) {
  return writesLikeRender(stage, ctx) ? RunFolderLock::Mode::Shared : RunFolderLock::Mode::Exclusive;
}

// A stage's outputs appear together when it succeeds and not at all when it fails
// (core/atomic_file.h); the render's frames (and a task's video segments) are committed one
// by one, so that it resumes.
void runInBatch(const StageInfo& stage, StageContext& ctx) {
  if (writesLikeRender(stage, ctx)) return stage.run(ctx);
  OutputBatch outputs;
  stage.run(ctx);
  outputs.commit();
}

// Seconds since `t0` on the steady clock.
double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The run's result as the MP4 holds it, with every stage's time; printed as one line and
// kept in run.json beside the MP4.
RunReport reportRun(const StageContext& ctx, std::vector<StageTiming> stages, double wallSeconds) {
  RunReport report;
  report.output = ctx.outDir / (ctx.scene.name + ".mp4");
  const video::Mp4Info info = video::readMp4Info(report.output);
  report.duration = info.duration;
  report.frames = info.frames;
  report.width = info.width;
  report.height = info.height;
  report.wallSeconds = wallSeconds;
  report.stages = std::move(stages);
  writeRunReport(ctx.outDir / "run.json", report);
  return report;
}

// The command line of `animconv mux` for the run's options.
std::vector<std::string> muxArguments(const Options& o, const StageContext& ctx) {
  std::vector<std::string> args{"mux", o.scenePath, "--out", ctx.outDir.string()};
  if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
  if (o.quiet) args.push_back("--quiet");
  if (o.preview) args.push_back("--preview");
  // The size and samples of the frames, for the key of the video segments (docs/video.md).
  if (!o.resolution.empty()) args.insert(args.end(), {"--resolution", o.resolution});
  if (o.spp > 0) args.insert(args.end(), {"--spp", std::to_string(o.spp)});
  if (!o.frames.empty()) args.insert(args.end(), {"--frames", o.frames});
  if (o.discardFrames) args.push_back("--discard-frames");
  return args;
}
}  // namespace

int runStage(const StageInfo& stage, const Options& o) {
  StageContext ctx = makeContext(o);
  const RunFolderLock lock(ctx.outDir, lockModeOf(stage, ctx), std::string("animconv ") + stage.name);
  runInBatch(stage, ctx);
  return kExitOk;
}

// Every stage in order (up to --stop-before), each timed. Every stage writes its outputs
// under temporary names, so an interrupted run leaves only complete files, and the render
// stage skips the frames already rendered: running again resumes.
int runPipeline(const Options& o) {
  const auto wallStart = std::chrono::steady_clock::now();
  StageContext ctx = makeContext(o);
  const auto& stages = pipelineStages();
  preflight(ctx.scene);  // what a later stage would find wrong, before the first one runs
  const RunFolderLock lock(ctx.outDir, RunFolderLock::Mode::Exclusive, "animconv run");
  std::vector<StageTiming> timings;
  std::unique_ptr<ChildStage> mux;
  for (const StageInfo& stage : stages) {
    if (stage.name == o.stopBefore) {
      if (!ctx.quiet) fmt::print(stderr, "animconv: the stages before {} done in {:.1f} s\n", o.stopBefore, secondsSince(wallStart));
      return kExitOk;
    }
    if (!ctx.quiet) fmt::print(stderr, "animconv: {}\n", stage.name);
    const auto stageStart = std::chrono::steady_clock::now();
    const std::string name = stage.name;
    if (name == "render") {
      // The mux runs beside the render in a fresh process (cli/child_stage.h), and encodes
      // each frame as the render hands it over.
      std::vector<std::string> args = muxArguments(o, ctx);
      args.push_back("--frames-from-stdin");
      // Its progress would only repeat the render's, on the same terminal; errors still show.
      if (!o.quiet) args.push_back("--quiet");
      // The mux holds the run's lock through an inherited descriptor.
      mux = std::make_unique<ChildStage>(args, lock.inheritableFd());
      ctx.frameSink = [&mux](int64_t f, const std::vector<uint8_t>* rgb, int width, int height) {
        video::writeStreamedFrame(mux->input(), f, rgb ? rgb->data() : nullptr, width, height);
      };
      stage.run(ctx);
      ctx.frameSink = nullptr;
    } else if (name == "mux") {
      if (const int code = mux->finish(); code != kExitOk) return code;
    } else {
      runInBatch(stage, ctx);
    }
    timings.push_back({stage.name, secondsSince(stageStart)});
  }
  const RunReport report = reportRun(ctx, std::move(timings), secondsSince(wallStart));
  fmt::print(stderr, "{}\n", summaryLine(report));
  return kExitOk;
}

}  // namespace animconv::cli
