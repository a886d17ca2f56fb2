#include "farm_test_support.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

namespace fs = std::filesystem;

namespace animconv::test {

std::string testClusterConf() { return ANIMCONV_TEST_SLURM_CONF; }

void useTestCluster() { ::setenv("SLURM_CONF", ANIMCONV_TEST_SLURM_CONF, 1); }

std::string shellPath(const fs::path& p) { return "'" + p.string() + "'"; }

CommandResult animconvCommand(const std::string& args) { return runCommand(animconvBinary() + " " + args); }

std::map<std::string, std::string> frameBytes(const fs::path& runDir) {
  std::map<std::string, std::string> frames;
  for (const auto& e : fs::directory_iterator(runDir / "frames"))
    if (e.path().extension() == ".png" && e.path().filename().string()[0] != '.')
      frames[e.path().filename().string()] = readFile(e.path());
  return frames;
}

nlohmann::json farmRecord(const fs::path& runDir) { return nlohmann::json::parse(readFile(runDir / "farm.json")); }

std::vector<int> renderProcesses(const fs::path& runDir, bool platesJob) {
  std::vector<int> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    // A process may end between the listing and the read: its cmdline then reads as an error.
    std::string cmdline;
    try {
      std::ifstream in(e.path() / "cmdline");
      cmdline.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
      continue;
    }
    std::vector<std::string> argv;
    std::istringstream words(cmdline);
    for (std::string w; std::getline(words, w, '\0');) argv.push_back(w);
    if (argv.size() < 2 || fs::path(argv[0]).filename() != "animconv" || argv[1] != "render") continue;
    if ((std::find(argv.begin(), argv.end(), "--plates-only") != argv.end()) != platesJob) continue;
    for (size_t i = 0; i + 1 < argv.size(); ++i)
      if (argv[i] == "--out" && fs::path(argv[i + 1]) == runDir) pids.push_back(std::stoi(name));
  }
  return pids;
}

std::string slurmOutput(const std::string& command) {
  return runCommand("SLURM_CONF=" + shellPath(fs::path(testClusterConf())) + " " + command).output;
}

}  // namespace animconv::test
