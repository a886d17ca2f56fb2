#include "farm/farm_run.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::farm {

namespace fs = std::filesystem;

fs::path farmRecordPath(const fs::path& runDir) { return runDir / "farm.json"; }

fs::path FarmRun::taskLog(int task) const { return logsDir() / ("render-" + taskJobId(task) + ".log"); }
fs::path FarmRun::muxLog() const { return logsDir() / ("mux-" + muxJob + ".log"); }
fs::path FarmRun::platesLog(int task) const { return logsDir() / ("plates-" + platesTaskJobId(task) + ".log"); }

void writeFarmRun(const FarmRun& r) {
  Json chunks = Json::array();
  for (const ChunkJob& c : r.chunks)
    chunks.push_back({{"task", c.chunk.task},
                      {"first", c.chunk.first},
                      {"last", c.chunk.last},
                      {"command", c.command},
                      {"log", fs::relative(r.taskLog(c.chunk.task), r.runDir).string()}});
  Json plates = Json::array();
  for (int t = 0; t < r.platesTasks(); ++t)
    plates.push_back({{"task", t},
                      {"command", r.platesCommands[static_cast<size_t>(t)]},
                      {"log", fs::relative(r.platesLog(t), r.runDir).string()}});
  const Json j = {
      {"scene", r.scene.string()},
      {"sceneName", r.sceneName},
      {"runFolder", r.runDir.string()},
      {"submitted", r.submitted},
      {"submittedEpoch", r.submittedEpoch},
      {"render", {{"width", r.width}, {"height", r.height}, {"spp", r.spp}, {"preview", r.preview}}},
      {"frames", {{"first", r.first}, {"last", r.last}}},
      {"retries", r.retries},
      {"retryBy", r.retryBy},
      {"prepare", r.prepare},
      {"platesJob", r.hasPlatesJob() ? Json{{"id", r.platesJob},
                                            {"script", fs::relative(r.platesScript(), r.runDir).string()},
                                            {"sbatch", r.platesSbatch},
                                            {"tasks", plates}}
                                      : Json()},
      {"renderJob",
       {{"id", r.renderJob}, {"script", fs::relative(r.renderScript(), r.runDir).string()}, {"sbatch", r.renderSbatch}}},
      {"chunks", chunks},
      {"muxJob",
       {{"id", r.muxJob},
        {"script", fs::relative(r.muxScript(), r.runDir).string()},
        {"sbatch", r.muxSbatch},
        {"command", r.muxCommand},
        {"log", fs::relative(r.muxLog(), r.runDir).string()}}},
  };
  writeJsonAtomic(farmRecordPath(r.runDir), j);
}

FarmRun readFarmRun(const fs::path& runDir) {
  const fs::path path = farmRecordPath(runDir);
  if (!fs::exists(path))
    throw InputError(path.string() + ": missing: not a run folder of 'animconv farm submit'");
  const Json j = readJsonFile(path);
  FarmRun r;
  try {
    r.runDir = fs::absolute(runDir).lexically_normal();
    r.scene = j.at("scene").get<std::string>();
    r.sceneName = j.at("sceneName").get<std::string>();
    r.submitted = j.at("submitted").get<std::string>();
    r.submittedEpoch = j.at("submittedEpoch").get<double>();
    const Json& render = j.at("render");
    r.width = render.at("width").get<int>();
    r.height = render.at("height").get<int>();
    r.spp = render.at("spp").get<int>();
    r.preview = render.at("preview").get<bool>();
    r.first = j.at("frames").at("first").get<int64_t>();
    r.last = j.at("frames").at("last").get<int64_t>();
    r.retries = j.at("retries").get<int>();
    r.retryBy = j.at("retryBy").get<std::string>();
    r.prepare = j.at("prepare").get<std::vector<std::string>>();
    // null, or missing from a record written before there were plates jobs: none.
    if (const auto plates = j.find("platesJob"); plates != j.end() && !plates->is_null()) {
      r.platesJob = plates->at("id").get<std::string>();
      r.platesSbatch = plates->at("sbatch").get<std::vector<std::string>>();
      for (const Json& t : plates->at("tasks")) r.platesCommands.push_back(t.at("command").get<std::vector<std::string>>());
      if (r.platesCommands.empty()) throw InputError(path.string() + ": not a farm record: a plates job with no task");
    }
    r.renderJob = j.at("renderJob").at("id").get<std::string>();
    r.renderSbatch = j.at("renderJob").at("sbatch").get<std::vector<std::string>>();
    for (const Json& c : j.at("chunks"))
      r.chunks.push_back({{c.at("task").get<int>(), c.at("first").get<int64_t>(), c.at("last").get<int64_t>()},
                          c.at("command").get<std::vector<std::string>>()});
    r.muxJob = j.at("muxJob").at("id").get<std::string>();
    r.muxSbatch = j.at("muxJob").at("sbatch").get<std::vector<std::string>>();
    r.muxCommand = j.at("muxJob").at("command").get<std::vector<std::string>>();
  } catch (const Json::exception& e) {
    throw InputError(path.string() + ": not a farm record: " + e.what());
  }
  return r;
}

}  // namespace animconv::farm
