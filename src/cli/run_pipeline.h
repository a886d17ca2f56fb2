#pragma once
// Running the stages: one stage alone (its subcommand), or every stage in order (`run`), each
// under the run folder's lock (core/run_folder_lock.h) and writing its outputs whole or not at
// all (core/atomic_file.h). Both return the process's exit code.
#include "cli/options.h"
#include "cli/stage_context.h"

namespace animconv::cli {

int runStage(const StageInfo& stage, const Options& o);

// Every stage up to --stop-before, each timed; the render streams its frames to a mux child.
int runPipeline(const Options& o);

}  // namespace animconv::cli
