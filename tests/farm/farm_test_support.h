#pragma once
// What the farm's cluster tests share: the fixture's cluster, animconv run from the source
// root, the run folders' files, and the render processes that Slurm started.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace animconv::test {

// Points SLURM_CONF at the cluster the CTest fixture started (scripts/slurm-local).
void useTestCluster();
std::string testClusterConf();

// `animconv ARGS` from the source root, stdout and stderr together.
CommandResult animconvCommand(const std::string& args);

std::string shellPath(const std::filesystem::path& p);

// frames/NNNNN.png of a run folder, by file name: their bytes.
std::map<std::string, std::string> frameBytes(const std::filesystem::path& runDir);

nlohmann::json farmRecord(const std::filesystem::path& runDir);

// The PIDs of the `animconv render` processes drawing frames into runDir, or with platesJob
// those of the plates job (render --plates-only) writing its plates.
std::vector<int> renderProcesses(const std::filesystem::path& runDir, bool platesJob = false);

// The output of a Slurm client command run against the test cluster.
std::string slurmOutput(const std::string& command);

}  // namespace animconv::test
