#include "cli/run_report.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/json_io.h"

namespace animconv::cli {

std::string humanDuration(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  const auto whole = static_cast<long long>(std::lround(seconds));
  if (whole < 3600) return fmt::format("{} min {} s", whole / 60, whole % 60);
  return fmt::format("{} h {} min", whole / 3600, whole / 60 % 60);
}

std::string summaryLine(const RunReport& r) {
  // Stages by their share of the wall time, largest first: where the time went.
  std::vector<StageTiming> stages = r.stages;
  std::stable_sort(stages.begin(), stages.end(), [](const auto& a, const auto& b) { return a.seconds > b.seconds; });
  std::string shares;
  for (const auto& s : stages)
    shares += fmt::format("{}{} {:.0f}%", shares.empty() ? "" : ", ", s.stage,
                          r.wallSeconds > 0 ? 100 * s.seconds / r.wallSeconds : 0.0);
  return fmt::format("animconv: {}: {:.2f} s, {} frames at {}x{}, made in {} ({})", r.output.string(), r.duration,
                     r.frames, r.width, r.height, humanDuration(r.wallSeconds), shares);
}

void writeRunReport(const std::filesystem::path& path, const RunReport& r) {
  Json stages = Json::array();
  for (const auto& s : r.stages) stages.push_back({{"stage", s.stage}, {"seconds", s.seconds}});
  writeJsonAtomic(path, Json{{"output", r.output.string()},
                             {"duration", r.duration},
                             {"frames", r.frames},
                             {"width", r.width},
                             {"height", r.height},
                             {"wallSeconds", r.wallSeconds},
                             {"stages", stages}});
}

}  // namespace animconv::cli
