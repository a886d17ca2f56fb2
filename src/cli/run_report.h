#pragma once
// What `animconv run` says when it is done: one line with the clip's duration, its frames,
// the wall time and the output path, and each stage's share of the time; the same figures
// in run.json beside the MP4 for scripts/bench.d/90-run.
#include <filesystem>
#include <string>
#include <vector>

namespace animconv::cli {

struct StageTiming {
  std::string stage;
  double seconds = 0;
};

struct RunReport {
  std::filesystem::path output;   // render/bank/bank.mp4
  double duration = 0;            // seconds of conversation in the MP4
  long long frames = 0;
  int width = 0, height = 0;
  double wallSeconds = 0;
  std::vector<StageTiming> stages;
};

// "animconv: render/bank/bank.mp4: 18.40 s, 552 frames at 1280x720, made in 3 min 12 s
//  (render 96%, speak 2%, ...)"
std::string summaryLine(const RunReport& report);

// "3 min 12 s", "4.2 s"
std::string humanDuration(double seconds);

// run.json: {"output", "duration", "frames", "width", "height", "wallSeconds", "stages": [{stage, seconds}]}
void writeRunReport(const std::filesystem::path& path, const RunReport& report);

}  // namespace animconv::cli
