#pragma once
// `farm status` and `farm wait` over the run folders of a batch.
#include <filesystem>
#include <vector>

namespace animconv::farm {

// Prints each run's status; returns 0 when every run made its MP4, 1 when any failed,
// kExitStillRunning otherwise. Throws InputError for a folder without farm.json.
int printStatus(const std::vector<std::filesystem::path>& runDirs, bool everyTask);

// Follows the runs with one progress bar over all their frames until every mux job has
// ended, then prints a summary; returns 0 when every run made its MP4, else 1, naming each
// failed task and its log.
int waitForRuns(const std::vector<std::filesystem::path>& runDirs, bool quiet);

}  // namespace animconv::farm
