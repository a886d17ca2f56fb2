// animconv: a scene file in, a movie clip of an animated conversation out (README.md).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "cli/child_stage.h"
#include "cli/preflight.h"
#include "cli/run_report.h"
#include "video/frame_stream.h"
#include "cli/stage_context.h"
#include "core/atomic_file.h"
#include "core/command_line.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/run_folder_lock.h"
#ifdef ANIMCONV_FARM
#include "farm/farm_command.h"
#endif
#include "video/mp4_info.h"

namespace animconv::cli {
namespace {

struct Options {
  std::string scenePath;
  std::string outDir;
  int threads = 0;
  bool quiet = false;
  bool preview = false;
  std::string resolution;
  int spp = 0;
  std::string frames;
  bool discardFrames = false;
  bool trace = false;
  bool framesFromStdin = false;
  bool verifyFrames = false;
  std::string renderReport;
  std::string layerFrames;
  std::string encodeSegmentsOf;
  std::string segmentsWithin;
  std::string stopBefore;
  std::string camera;  // direct: "fixed" or "auto" instead of the scene's stage.camera
};

StageContext makeContext(const Options& o) {
  StageContext ctx;
  ctx.scene = scene::loadScene(o.scenePath);
  ctx.scenePath = o.scenePath;
  ctx.outDir = o.outDir.empty() ? std::filesystem::path("render") / ctx.scene.name
                                : std::filesystem::path(o.outDir);
  ctx.threads = o.threads;
  ctx.quiet = o.quiet;
  ctx.preview = o.preview;
  if (!o.resolution.empty()) ctx.resolution = parseResolution(o.resolution);
  if (o.spp > 0) ctx.spp = o.spp;
  if (!o.frames.empty()) ctx.frames = parseFrameRange(o.frames);
  if (!o.layerFrames.empty()) ctx.layerFrames = parseFrameRange(o.layerFrames, "--set-layer-frames");
  if (!o.encodeSegmentsOf.empty()) ctx.encodeSegmentsOf = parseFrameRange(o.encodeSegmentsOf, "--encode-segments");
  if (!o.segmentsWithin.empty()) ctx.segmentsWithin = parseFrameRange(o.segmentsWithin, "--segments-within");
  ctx.discardFrames = o.discardFrames;
  ctx.trace = o.trace;
  ctx.framesFromStdin = o.framesFromStdin;
  ctx.verifyFrames = o.verifyFrames;
  ctx.renderReport = o.renderReport;
  if (o.camera == "fixed") ctx.scene.stage.camera = scene::Camera{};  // the default two-shot
  if (o.camera == "auto") ctx.scene.stage.camera.direction = scene::CameraDirection::Auto;
  ProgressReporter::setQuietByDefault(o.quiet);
  return ctx;
}

void addCommonOptions(CLI::App* cmd, Options& o) {
  cmd->add_option("scene", o.scenePath, "Scene file, e.g. scenes/bank.json")->required();
  cmd->add_option("--out", o.outDir, "Run folder (default: render/<scene name>/)");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 256));
  cmd->add_flag("--quiet,-q", o.quiet, "No progress output");
  // Every stage accepts it, so one command line can drive the whole pipeline; behave uses it.
  cmd->add_flag("--trace", o.trace, "Write the PaT-Nets' transitions to trace/ (behave)");
}

void addRenderOptions(CLI::App* cmd, Options& o) {
  cmd->add_flag("--preview", o.preview, "Small and fast: 640x360, 1 sample per pixel");
  cmd->add_option("--resolution", o.resolution, "Image size WIDTHxHEIGHT (default: the scene's)");
  cmd->add_option("--spp", o.spp, "Samples per pixel (default: the scene's)")->check(CLI::Range(1, 1024));
  cmd->add_option("--frames", o.frames, "Only frames FIRST:LAST (inclusive)");
}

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

int runStage(const StageInfo& stage, const Options& o) {
  StageContext ctx = makeContext(o);
  const RunFolderLock lock(ctx.outDir, lockModeOf(stage, ctx), std::string("animconv ") + stage.name);
  runInBatch(stage, ctx);
  return kExitOk;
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

int checkScene(const std::string& path) {
  scene::Scene s = scene::loadScene(path);
  std::string names = s.agents.front().name;
  for (size_t i = 1; i < s.agents.size(); ++i)
    names += (i + 1 == s.agents.size() ? " and " : ", ") + s.agents[i].name;
  const std::string checked = preflight(s);
  fmt::print("{}: valid scene '{}' with agents {}; {}\n", path, s.name, names, checked);
  return kExitOk;
}

// `run`: every stage in order, up to --stop-before.
void addRunCommand(CLI::App& app, Options& o, int& exitCode) {
  auto* run = app.add_subcommand("run", "Run every stage: scene file to render/<scene>/<scene>.mp4");
  addCommonOptions(run, o);
  addRenderOptions(run, o);
  run->add_flag("--discard-frames", o.discardFrames, "Delete frames/ after a successful mux");
  std::vector<std::string> stageNames;
  for (const StageInfo& stage : pipelineStages()) stageNames.emplace_back(stage.name);
  run->add_option("--stop-before", o.stopBefore, "Run only the stages before this one (e.g. render)")
      ->check(CLI::IsMember(stageNames));
  run->callback([&] { exitCode = runPipeline(o); });
}

// A render alone, or a farm task's chunk of one (docs/farm.md).
void addRenderStageOptions(CLI::App* cmd, Options& o) {
  addRenderOptions(cmd, o);
  cmd->add_option("--report", o.renderReport, "Write the render's counts and timings to this JSON file");
  cmd->add_option("--set-layer-frames", o.layerFrames,
                  "Build the set layer for the figures of frames FIRST:LAST (default: --frames); a chunk of a "
                  "clip gives the clip's, to draw the bytes a render of the whole clip draws");
  cmd->add_option("--encode-segments", o.encodeSegmentsOf,
                  "Also encode the video segments of the clip FIRST:LAST that lie within --frames, into "
                  "segments/, as a farm task does (docs/farm.md)");
}

// The mux of finished frames, of frames streamed from `run`, or of a farm task's segments.
void addMuxStageOptions(CLI::App* cmd, Options& o) {
  cmd->add_flag("--discard-frames", o.discardFrames, "Delete frames/ after a successful mux");
  cmd->add_option("--frames", o.frames, "Only frames FIRST:LAST (inclusive), with their stretch of the speech");
  cmd->add_flag("--preview", o.preview, "Encode fast (libx264's superfast preset) for a preview");
  cmd->add_flag("--frames-from-stdin", o.framesFromStdin,
                "Take the frames from animconv run through stdin as they are rendered");
  cmd->add_flag("--verify-frames", o.verifyFrames,
                "Refuse, before writing anything, a frame that is missing or not of this animation at "
                "the render size (--resolution, --spp, --preview as for render)");
  cmd->add_option("--resolution", o.resolution,
                  "The size the frames were rendered at (the key of --verify-frames and of the video segments)");
  cmd->add_option("--spp", o.spp, "The samples per pixel the frames were rendered with (as --resolution)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--segments-within", o.segmentsWithin,
                  "Only encode the clip's video segments that lie within frames FIRST:LAST, into segments/; "
                  "no MP4 (a farm task's share)");
}

// One command per stage, each with the options that stage reads.
void addStageCommands(CLI::App& app, Options& o, int& exitCode) {
  for (const StageInfo& stage : pipelineStages()) {
    auto* cmd = app.add_subcommand(stage.name, std::string(stage.summary) + "; writes " + stage.output);
    addCommonOptions(cmd, o);
    std::string name = stage.name;
    if (name == "render") addRenderStageOptions(cmd, o);
    if (name == "direct")
      cmd->add_option("--camera", o.camera, "Film with the default fixed two-shot or by the idioms, whatever the scene says")
          ->check(CLI::IsMember({"fixed", "auto"}));
    if (name == "mux") addMuxStageOptions(cmd, o);
    const StageInfo* info = &stage;
    cmd->callback([&o, &exitCode, info] { exitCode = runStage(*info, o); });
  }
}

// The whole scene as glTF, for Blender or three.js: on demand, not part of run.
void addExportCommand(CLI::App& app, Options& o, int& exitCode) {
  static const StageInfo exportStage{"export", "Write the figures, set, lights and cameras as one glTF file",
                                     "scene.glb", stageExport};
  auto* exportCmd = app.add_subcommand("export", std::string(exportStage.summary) + "; writes scene.glb");
  addCommonOptions(exportCmd, o);
  exportCmd->callback([&] { exitCode = runStage(exportStage, o); });
}

void addCheckCommand(CLI::App& app, std::string& checkPath, int& exitCode) {
  auto* check = app.add_subcommand("check", "Validate a scene and what its run needs (voices, figures, models/); exit 2 when something is wrong");
  check->add_option("scene", checkPath, "Scene file")->required();
  check->callback([&] { exitCode = checkScene(checkPath); });
}

}  // namespace
}  // namespace animconv::cli

int main(int argc, char** argv) {
  using namespace animconv;
  using namespace animconv::cli;
  // Past a file size limit (ulimit -f, a batch system's), a write fails with EFBIG and the
  // stage reports it, instead of the process being killed with nothing said.
  ::signal(SIGXFSZ, SIG_IGN);

  CLI::App app{"animconv: animated conversation among two to four agents, from a scene file to an MP4\n"
               "(after Cassell, Pelachaud, Badler, Steedman et al., SIGGRAPH '94)"};
  app.set_version_flag("--version", std::string("animconv ") + ANIMCONV_VERSION);
  app.require_subcommand(1);
  Options o;
  int exitCode = kExitOk;
  std::string checkPath;
  addRunCommand(app, o, exitCode);
  addStageCommands(app, o, exitCode);
  addExportCommand(app, o, exitCode);
  addCheckCommand(app, checkPath, exitCode);
#ifdef ANIMCONV_FARM
  farm::addFarmCommand(app, exitCode);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  } catch (const Error& e) {
    std::fprintf(stderr, "animconv: %s\n", e.what());
    return e.isInputError() ? kExitBadInput : kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "animconv: %s\n", e.what());
    return kExitFailure;
  }
  return exitCode;
}
