#pragma once
// What the command line sets, for every subcommand at once (main.cpp declares which command
// reads which), and the stage context it makes: the scene read and validated, the run folder,
// the overrides parsed.
#include <string>

#include "cli/stage_context.h"

namespace animconv::cli {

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
  bool platesOnly = false;
  std::string layerFrames;
  std::string encodeSegmentsOf;
  std::string segmentsWithin;
  std::string stopBefore;
  std::string camera;  // direct: "fixed" or "auto" instead of the scene's stage.camera
};

// Reads the scene; throws the located error of a bad scene or of a malformed range or size.
StageContext makeContext(const Options& o);

}  // namespace animconv::cli
