// animconv: a scene file in, a movie clip of an animated conversation out (README.md). The
// command line: each subcommand and the options it reads; what they do is in run_pipeline.h
// (the stages), preflight.h (check) and farm/ (farm).
#include <CLI/CLI.hpp>

#include <signal.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli/options.h"
#include "cli/preflight.h"
#include "cli/run_pipeline.h"
#include "cli/stage_context.h"
#include "core/error.h"
#ifdef ANIMCONV_FARM
#include "farm/farm_command.h"
#endif

namespace animconv::cli {
namespace {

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
  cmd->add_flag("--plates-only", o.platesOnly,
                "Only trace the still plate of each shot of --frames into plates/ (those not there yet) and "
                "render no frame; later renders read them, as a farm's tasks do (docs/farm.md)");
  cmd->add_option("--plate-share", o.plateShare,
                  "With --plates-only: trace share INDEX of COUNT of the plates' rows (the plates end to end in "
                  "the order the shots first need them, cut into COUNT even runs; a part of a plate is "
                  "written as a band), as a farm's plates array does")
      ->type_name("INDEX/COUNT");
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
                  "Only encode the clip's video segments that lie within frames FIRST:LAST, into segments/, "
                  "and those it shares with the chunks beside once all their frames are on disk; no MP4 (a "
                  "farm task's share)");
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
