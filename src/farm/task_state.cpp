#include "farm/task_state.h"

#include "core/json_io.h"

namespace animconv::farm {

std::optional<TaskState> readTaskState(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  try {
    const Json j = readJsonFile(path);
    TaskState s;
    s.state = j.at("state").get<std::string>();
    s.attempt = j.at("attempt").get<int>();
    if (!j.at("exitCode").is_null()) s.exitCode = j.at("exitCode").get<int>();
    s.host = j.at("host").get<std::string>();
    s.job = j.at("job").get<std::string>();
    s.started = j.at("started").get<double>();
    if (!j.at("ended").is_null()) s.ended = j.at("ended").get<double>();
    return s;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string noteFunctionScript() {
  return R"sh(# note STATE EXIT-CODE ENDED: this job's state for `animconv farm status` (farm/task_state.h).
note() {
  printf '{"state": "%s", "attempt": %d, "exitCode": %s, "host": "%s", "job": "%s", "started": %s, "ended": %s}\n' \
    "$1" "$attempt" "$2" "$(hostname -s)" "${SLURM_JOB_ID:-}" "$started" "$3" >"$state_file.tmp-$$" &&
    mv -f "$state_file.tmp-$$" "$state_file"
}
)sh";
}

}  // namespace animconv::farm
