#pragma once
// What the command line sets, for every subcommand at once (main.cpp declares which command
// reads which), and the stage context it makes: the scene read and validated, the run folder,
// the overrides parsed.
#include <string>

#include "cli/stage_context.h"

namespace animconv::cli {

// The switches as the stages read them (StageSwitches), and the values still to be parsed.
struct Options : StageSwitches {
  std::string scenePath;
  std::string outDir;
  std::string resolution;
  int spp = 0;
  std::string frames;
  std::string layerFrames;
  std::string plateShare;
  std::string encodeSegmentsOf;
  std::string segmentsWithin;
  std::string stopBefore;
  std::string camera;  // direct: "fixed" or "auto" instead of the scene's stage.camera
};

// Reads the scene; throws the located error of a bad scene or of a malformed range or size.
StageContext makeContext(const Options& o);

}  // namespace animconv::cli
