#pragma once
// What every stage subcommand receives: the validated scene, the run folder, and the
// command line's overrides. `animconv run` passes one context through every stage.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/render_size.h"
#include "scene/scene.h"

namespace animconv::cli {

// The command line's switches, which a stage reads as they were given (cli/options.h holds
// them while parsing, the context passes them on).
struct StageSwitches {
  int threads = 0;                // 0: all cores
  bool quiet = false;
  bool preview = false;           // small and fast
  bool discardFrames = false;     // --discard-frames
  bool trace = false;             // --trace: write the nets' transitions
  bool framesFromStdin = false;   // mux: run hands the frames over
  bool verifyFrames = false;      // mux: refuse a missing or stale frame
  bool platesOnly = false;        // render --plates-only: the still plates, no frame
  std::string renderReport;       // render --report: its timings as JSON
};

struct StageContext : StageSwitches {
  scene::Scene scene;
  std::filesystem::path scenePath;                         // the file it was read from
  std::filesystem::path outDir;                            // render/<scene name>/ by default
  std::optional<std::pair<int, int>> resolution;           // --resolution WxH
  std::optional<int> spp;                                  // --spp N
  std::optional<std::pair<int64_t, int64_t>> frames;       // --frames A:B (inclusive)
  std::optional<std::pair<int64_t, int64_t>> layerFrames;  // render --set-layer-frames A:B
  std::optional<std::pair<int, int>> plateShare;           // render --plate-share I/N (with --plates-only)
  // render --encode-segments A:B: the video segments of clip A:B within --frames are encoded
  // as they are drawn, by a mux child (mux --segments-within), for a farm's mux to join.
  std::optional<std::pair<int64_t, int64_t>> encodeSegmentsOf;
  std::optional<std::pair<int64_t, int64_t>> segmentsWithin;  // mux --segments-within A:B
  // render: called in frame order with each frame's 8-bit sRGB pixels, or null for a frame
  // already on disk (run hands them to its mux child, video/frame_stream.h).
  std::function<void(int64_t frame, const std::vector<uint8_t>* rgb, int width, int height)> frameSink;
};

// The size and samples a render with these options draws (and the mux's --verify-frames
// expects), render/render_size.h.
inline render::RenderSize renderSizeOf(const StageContext& ctx) {
  return render::renderSizeFor(ctx.scene, ctx.preview, ctx.resolution, ctx.spp);
}

using StageFn = void (*)(const StageContext&);

struct StageInfo {
  const char* name;     // the subcommand: "plan"
  const char* summary;  // one line for --help
  const char* output;   // what it writes into the run folder
  StageFn run;
};

// The pipeline in order (README.md's table); each stage's function lives in cmd_<stage>.cpp.
const std::vector<StageInfo>& pipelineStages();

void stagePlan(const StageContext&);
void stageSay(const StageContext&);
void stageSpeak(const StageContext&);
void stageBehave(const StageContext&);
void stageAnimate(const StageContext&);
void stageDirect(const StageContext&);
void stageRender(const StageContext&);
void stageMux(const StageContext&);
void stageExport(const StageContext&);  // not part of run: the scene as one glTF file

}  // namespace animconv::cli
