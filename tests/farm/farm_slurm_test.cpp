// `animconv farm` on a real one-node Slurm cluster (the fixture's, scripts/slurm-local): the
// jobs are really scheduled, requeued and cancelled by Slurm. Clips are tiny (64x36 or
// 128x72, one sample, a few dozen frames) so that the cases stay within seconds.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <regex>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "farm_test_support.h"
#include "render/frame_key.h"

namespace fs = std::filesystem;
using namespace animconv;
using namespace animconv::test;

namespace {

constexpr const char* kBank = "scenes/bank.json";
constexpr const char* kTiny = " --resolution 64x36 --spp 1";

CommandResult submit(const std::string& args) { return animconvCommand("farm submit -q " + args); }

// The chunks in farm.json tile first..last in order, and the mux depends on each of them.
void requireJobLayout(const fs::path& run, int chunks, int64_t first, int64_t last) {
  const auto record = farmRecord(run);
  const auto& c = record.at("chunks");
  REQUIRE(c.size() == static_cast<size_t>(chunks));
  int64_t next = first;
  std::string dependency = "--dependency=afterok";
  const std::string job = record.at("renderJob").at("id").get<std::string>();
  for (size_t i = 0; i < c.size(); ++i) {
    CHECK(c[i].at("task").get<int>() == static_cast<int>(i));
    CHECK(c[i].at("first").get<int64_t>() == next);
    next = c[i].at("last").get<int64_t>() + 1;
    dependency += ":" + job + "_" + std::to_string(i);
    CHECK(fs::exists(run / c[i].at("log").get<std::string>()));  // a log per task, named by task
  }
  CHECK(next == last + 1);
  const auto sbatch = record.at("muxJob").at("sbatch").get<std::vector<std::string>>();
  CHECK(std::find(sbatch.begin(), sbatch.end(), dependency) != sbatch.end());
}

// Renders `clip` of the bank on this machine into base/one-machine, then submits it to the
// farm in `chunks` chunks into run: the reference a killed farm run must end up equal to.
void oneMachineThenSubmit(const std::string& clip, const fs::path& base, const fs::path& run, int chunks,
                          const std::string& options = "") {
  const auto one = animconvCommand(std::string("run ") + kBank + " -q" + clip + " --out " + shellPath(base / "one-machine"));
  INFO(one.output);
  REQUIRE(one.exitCode == 0);
  const auto r =
      submit(std::string(kBank) + clip + " --chunks " + std::to_string(chunks) + options + " --out " + shellPath(run));
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
}

// The whole files in a folder (not the temporaries of files being written); 0 when it is missing.
size_t wholeFiles(const fs::path& dir) {
  size_t n = 0;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string()[0] != '.';
  return n;
}

// SIGKILL, which nothing can catch, to the run's render processes (or its plates tasks') once
// `ready` holds while they run; fails after three minutes.
template <typename Ready>
void killRenderWhen(const fs::path& run, bool platesJob, Ready ready) {
  std::vector<int> pids;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  for (;;) {
    REQUIRE(std::chrono::steady_clock::now() < deadline);
    pids = renderProcesses(run, platesJob);
    if (!pids.empty() && ready()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (int pid : pids) ::kill(pid, SIGKILL);
}

// The plates array ran with `platesTasks` tasks (a task a chunk, up to plateTasks and four a
// plate); its tasks traced the clip's
// still plates between them and all ended before any render task started; every render task
// read its plates and traced none.
void requirePlatesBeforeTasks(const fs::path& run, size_t plates, size_t platesTasks) {
  const auto record = farmRecord(run);
  REQUIRE(record.at("platesJob").is_object());
  const std::string array = record.at("platesJob").at("id");
  const auto& tasks = record.at("platesJob").at("tasks");
  REQUIRE(tasks.size() == platesTasks);
  std::string dependency = "--dependency=afterok";
  for (size_t t = 0; t < tasks.size(); ++t) dependency += ":" + array + "_" + std::to_string(t);
  const auto sbatch = record.at("renderJob").at("sbatch").get<std::vector<std::string>>();
  CHECK(std::find(sbatch.begin(), sbatch.end(), dependency) != sbatch.end());
  CHECK(std::find(sbatch.begin(), sbatch.end(), "--kill-on-invalid-dep=yes") != sbatch.end());
  double platesEnded = 0;
  int traced = 0;
  for (size_t t = 0; t < tasks.size(); ++t) {
    INFO("plates task " << t);
    const std::string log = readFile(run / tasks[t].at("log").get<std::string>());
    INFO(log);
    CHECK(log.find("animconv farm: plates task " + std::to_string(t) + " done") != std::string::npos);
    const fs::path state = run / "farm" / "plates" / (std::to_string(t) + ".json");
    const auto done = nlohmann::json::parse(readFile(state));
    CHECK(done.at("state") == "done");
    platesEnded = std::max(platesEnded, done.at("ended").get<double>());
    const auto made = nlohmann::json::parse(readFile(run / "farm" / "plates" / (std::to_string(t) + ".render.json")));
    CHECK(made.at("stillPlatesTraced").get<int>() >= 1);  // every share holds a plate or a band of one
    traced += made.at("stillPlatesTraced").get<int>();
  }
  // Each plate whole in one task, or in bands across several (render/plate_pass.h).
  CHECK(traced >= static_cast<int>(plates));
  CHECK(traced == static_cast<int>(wholeFiles(run / "plates")));
  if (platesTasks > plates) CHECK(traced > static_cast<int>(plates));
  for (size_t i = 0; i < record.at("chunks").size(); ++i) {
    INFO("task " << i);
    const auto task = nlohmann::json::parse(readFile(run / "farm" / "tasks" / (std::to_string(i) + ".json")));
    CHECK(task.at("started").get<double>() >= platesEnded);
    const auto report = nlohmann::json::parse(readFile(run / "farm" / "tasks" / (std::to_string(i) + ".render.json")));
    CHECK(report.at("stillPlatesTraced") == 0);
    CHECK(report.at("stillPlatesRead").get<int>() >= 1);
  }
}

// No plates array (a partition of one node): the render array waits for nothing, and its
// tasks traced the clip's plates themselves, each reading or tracing its shots' plates (two
// tasks at once on the node may both trace a plate of a shot they share).
void requireTasksTracedPlates(const fs::path& run, size_t plates) {
  const auto record = farmRecord(run);
  CHECK(record.at("platesJob").is_null());
  for (const std::string& arg : record.at("renderJob").at("sbatch").get<std::vector<std::string>>())
    CHECK(arg.rfind("--dependency", 0) == std::string::npos);
  int traced = 0;
  for (size_t i = 0; i < record.at("chunks").size(); ++i) {
    INFO("task " << i);
    const auto report = nlohmann::json::parse(readFile(run / "farm" / "tasks" / (std::to_string(i) + ".render.json")));
    traced += report.at("stillPlatesTraced").get<int>();
    CHECK(report.at("stillPlatesTraced").get<int>() + report.at("stillPlatesRead").get<int>() >= 1);
  }
  CHECK(traced >= static_cast<int>(plates));
  CHECK(wholeFiles(run / "plates") == plates);
}

}  // namespace

TEST_CASE("a clip rendered in 1, 3 and 7 chunks has the frames and MP4 bytes of one machine's run") {
  useTestCluster();
  const fs::path base = scratchDir("farm-chunkings");
  // 91 frames: video segments 10-39, 40-69 and 70-100 (docs/video.md). Three chunks are cut
  // at 41 and 71, so two segments are shared by two chunks each; seven chunks share every
  // segment among two or three. Either way the tasks encode every segment (a shared one by
  // the task that draws its part last), and the mux only joins them.
  const std::string clip = std::string(" --frames 10:100") + kTiny;
  const auto one = animconvCommand(std::string("run ") + kBank + " -q" + clip + " --out " + shellPath(base / "one-machine"));
  INFO(one.output);
  REQUIRE(one.exitCode == 0);
  const auto expectedFrames = frameBytes(base / "one-machine");
  REQUIRE(expectedFrames.size() == 91);
  const std::string expectedMp4 = readFile(base / "one-machine" / "bank.mp4");

  std::string runs;
  // With 3 chunks, no plates array: the test cluster has one node, on which the tasks trace
  // their own plates; with 1 chunk none either, though three plates tasks are allowed, since
  // one task traces every plate as soon as an array would. With 7, an array of three tasks
  // for the two plates, which trace them in bands.
  const auto platesArray = [](int chunks) { return chunks == 7; };
  for (int chunks : {1, 3, 7}) {
    const fs::path run = base / ("chunks-" + std::to_string(chunks));
    const auto r = submit(std::string(kBank) + clip + " --chunks " + std::to_string(chunks) +
                          (chunks != 3 ? " --plate-tasks 3" : "") + " --out " + shellPath(run));
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    // Frames 10:100 are of two camera setups: two plates, traced by as many tasks as allowed.
    const std::string platesJob = platesArray(chunks) ? "plates job [0-9]+ \\(3 tasks\\), " : "";
    CHECK(std::regex_search(r.output, std::regex("bank: " + platesJob + "render job [0-9]+ \\(" + std::to_string(chunks) +
                                                 " tasks, frames 10:100 at 64x36, 1 spp\\), mux job [0-9]+")));
    runs += " " + shellPath(run);
  }
  const auto waited = animconvCommand("farm wait -q" + runs);
  INFO(waited.output);
  REQUIRE(waited.exitCode == 0);

  for (int chunks : {1, 3, 7}) {
    const fs::path run = base / ("chunks-" + std::to_string(chunks));
    INFO(chunks << " chunks");
    requireJobLayout(run, chunks, 10, 100);
    if (platesArray(chunks)) requirePlatesBeforeTasks(run, 2, 3);
    else requireTasksTracedPlates(run, 2);
    CHECK(frameBytes(run) == expectedFrames);
    CHECK(readFile(run / "bank.mp4") == expectedMp4);
    // Every segment encoded by a task, the shared ones too: the mux only joins.
    const auto record = farmRecord(run);
    if (chunks == 3) {
      CHECK(record.at("chunks")[1].at("first") == 41);
      CHECK(record.at("chunks")[2].at("first") == 71);
    }
    for (const char* segment : {"00010.seg", "00040.seg", "00070.seg"}) CHECK(fs::exists(run / "segments" / segment));
    const std::string muxLog = readFile(run / record.at("muxJob").at("log").get<std::string>());
    INFO(muxLog);
    CHECK(muxLog.find(fmt::format("mux: 3 video segments joined from {}, 0 encoded here", (run / "segments").string())) !=
          std::string::npos);
    // The joined stream decodes cleanly, every frame of it.
    CHECK(runCommand("ffmpeg -nostdin -v error -i " + shellPath(run / "bank.mp4") + " -f null - 2>&1").output.empty());
    CHECK(runCommand("ffprobe -v error -select_streams v -count_packets -show_entries stream=nb_read_packets -of csv=p=0 " +
                     shellPath(run / "bank.mp4")).output.find("91") == 0);
    const auto status = animconvCommand("farm status " + shellPath(run));
    INFO(status.output);
    CHECK(status.exitCode == 0);
    if (platesArray(chunks))
      CHECK(status.output.find("done; frames 91/91 on disk; plates: done (3 of 3 tasks done)") != std::string::npos);
    else
      CHECK(status.output.find("done; frames 91/91 on disk; tasks: ") != std::string::npos);
    CHECK(status.output.find("tasks: 0 pending, 0 running, " + std::to_string(chunks) +
                             " done, 0 failed; mux: done") != std::string::npos);
    // Without Slurm (its jobs forgotten, or the controller gone), the run folder still tells.
    const auto offline = runCommand("PATH=/nonexistent " + animconvBinary() + " farm status " + shellPath(run));
    INFO(offline.output);
    CHECK(offline.exitCode == 0);
    CHECK(offline.output.find(std::to_string(chunks) + " done, 0 failed; mux: done") != std::string::npos);
    CHECK(offline.output.find("Slurm does not answer") != std::string::npos);
  }
}

TEST_CASE("a batch of two scenes: each mux waits only for its own scene's chunks") {
  useTestCluster();
  const fs::path base = scratchDir("farm-batch");
  // Held, so that the queue can be read before anything runs; with a plates task each, which
  // the test cluster's one node would not have.
  const auto r = submit(std::string(kBank) + " scenes/train.json --frames 0:9 --chunks 2 --plate-tasks 1 --sbatch-arg=--hold" +
                        kTiny + " --out " + shellPath(base));
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const auto bank = farmRecord(base / "bank"), train = farmRecord(base / "train");
  std::vector<std::string> jobs;
  for (const auto* record : {&bank, &train}) {
    const auto* other = record == &bank ? &train : &bank;
    const std::string own = record->at("renderJob").at("id"), foreign = other->at("renderJob").at("id");
    const std::string mux = record->at("muxJob").at("id");
    const std::string shown = slurmOutput("scontrol show job " + mux);
    INFO(shown);
    CHECK(shown.find("Dependency=afterok:" + own + "_0(unfulfilled),afterok:" + own + "_1(unfulfilled)") !=
          std::string::npos);
    CHECK(shown.find(foreign + "_") == std::string::npos);
    // The array waits for its own scene's plates task (frames 0:9 are of one camera setup).
    const std::string plates = record->at("platesJob").at("id");
    const std::string array = slurmOutput("scontrol show job " + own);
    INFO(array);
    CHECK(array.find("Dependency=afterok:" + plates + "_0(unfulfilled)") != std::string::npos);
    jobs.insert(jobs.end(), {plates, own, mux});
  }
  const auto pending = animconvCommand("farm status " + shellPath(base / "bank") + " " + shellPath(base / "train"));
  INFO(pending.output);
  CHECK(pending.exitCode == 3);  // still running
  CHECK(pending.output.find("tasks: 2 pending, 0 running, 0 done, 0 failed; mux: pending") != std::string::npos);

  // A folder whose run still has jobs queued is not submitted to again.
  const auto again = submit(std::string(kBank) + " --frames 0:9" + kTiny + " --out " + shellPath(base / "bank"));
  INFO(again.output);
  CHECK(again.exitCode == 2);
  CHECK(again.output.find("is still going") != std::string::npos);

  std::string release = "scontrol release";
  for (const auto& j : jobs) release += " " + j;
  slurmOutput(release);
  const auto waited = animconvCommand("farm wait -q " + shellPath(base / "bank") + " " + shellPath(base / "train"));
  INFO(waited.output);
  REQUIRE(waited.exitCode == 0);
  for (const char* scene : {"bank", "train"}) {
    CHECK(frameBytes(base / scene).size() == 10);
    CHECK(fs::file_size(base / scene / (std::string(scene) + ".mp4")) > 0);
  }
}

TEST_CASE("a task killed mid-render is retried and resumes from its frames on disk") {
  useTestCluster();
  const fs::path base = scratchDir("farm-killed"), run = base / "farm";
  const std::string clip = " --frames 0:89 --resolution 128x72 --spp 1";
  oneMachineThenSubmit(clip, base, run, 1);
  // Once five frames are on disk.
  killRenderWhen(run, false, [&] { return wholeFiles(run / "frames") >= 5; });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  // What it left: whole frames only, each carrying its key; the retry waits in the queue.
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(run / "frames")) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') continue;  // a temporary of the frame it was writing
    before[name] = e.last_write_time();
    auto in = OIIO::ImageInput::open(e.path().string());
    REQUIRE(in);
    std::vector<unsigned char> pixels(128 * 72 * 3);
    CHECK(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
    CHECK_FALSE(render::readFrameKey(e.path()).settings.empty());
  }
  INFO(before.size() << " frames were on disk when the task was killed");
  REQUIRE(before.size() >= 5);
  REQUIRE(before.size() < 90);

  const auto waited = animconvCommand("farm wait -q " + shellPath(run));
  INFO(waited.output);
  REQUIRE(waited.exitCode == 0);
  CHECK(waited.output.find("(1 retried") != std::string::npos);
  const std::string log = readFile(run / farmRecord(run).at("chunks")[0].at("log").get<std::string>());
  INFO(log);
  CHECK(log.find("task 0 failed with exit 137 on attempt 1; retrying") != std::string::npos);
  CHECK(log.find("task 0, attempt 2 of 3") != std::string::npos);
  CHECK(nlohmann::json::parse(readFile(run / "farm" / "tasks" / "0.json")).at("attempt") == 2);
  // The second attempt kept the first one's frames and drew the rest.
  const auto report = nlohmann::json::parse(readFile(run / "farm" / "tasks" / "0.render.json"));
  CHECK(report.at("skipped").get<size_t>() >= before.size());
  for (const auto& e : fs::directory_iterator(run / "frames")) {
    CHECK(e.path().filename().string()[0] != '.');  // no temporary left
    const auto it = before.find(e.path().filename().string());
    if (it != before.end()) CHECK(e.last_write_time() == it->second);
  }
  CHECK(frameBytes(run) == frameBytes(base / "one-machine"));
  CHECK(readFile(run / "bank.mp4") == readFile(base / "one-machine" / "bank.mp4"));
  // The retry encoded the video segments too, and left no temporary of one.
  std::vector<std::string> segments;
  for (const auto& e : fs::directory_iterator(run / "segments")) segments.push_back(e.path().filename().string());
  std::sort(segments.begin(), segments.end());
  CHECK(segments == std::vector<std::string>{"00000.seg", "00030.seg", "00060.seg"});
}

TEST_CASE("a plates task killed mid-trace is retried, keeps the plates it wrote, and the render tasks trace none") {
  useTestCluster();
  const fs::path base = scratchDir("farm-plates-killed"), run = base / "farm";
  // Frames of three camera setups (establishing, a closer shot, an over-the-shoulder one), at a
  // size whose plates take long enough to be caught between two; two chunks, and one plates
  // task that traces all three (on the test cluster's one node there would be none).
  const std::string clip = " --frames 40:139 --resolution 640x360 --spp 1";
  oneMachineThenSubmit(clip, base, run, 2, " --plate-tasks 1");
  // The plates task's render, once its first plate is on disk.
  killRenderWhen(run, true, [&] { return wholeFiles(run / "plates") >= 1; });

  const auto waited = animconvCommand("farm wait -q " + shellPath(run));
  INFO(waited.output);
  REQUIRE(waited.exitCode == 0);
  const auto record = farmRecord(run);
  const auto& tasks = record.at("platesJob").at("tasks");
  REQUIRE(tasks.size() == 1);
  const std::string log = readFile(run / tasks[0].at("log").get<std::string>());
  INFO(log);
  CHECK(log.find("plates task 0 failed with exit 137 on attempt 1; retrying") != std::string::npos);
  CHECK(log.find("plates task 0, attempt 2 of 3") != std::string::npos);
  // The second attempt kept what the first one wrote and traced the rest; no task traced one.
  const auto plates = nlohmann::json::parse(readFile(run / "farm" / "plates" / "0.render.json"));
  CHECK(plates.at("stillPlatesExisted").get<int>() >= 1);
  CHECK(plates.at("stillPlatesExisted").get<int>() + plates.at("stillPlatesTraced").get<int>() == 3);
  for (int task = 0; task < 2; ++task) {
    const auto report = nlohmann::json::parse(readFile(run / "farm" / "tasks" / (std::to_string(task) + ".render.json")));
    CHECK(report.at("stillPlatesTraced") == 0);
  }
  CHECK(wholeFiles(run / "plates") == 3);
  for (const auto& e : fs::directory_iterator(run / "plates")) CHECK(e.path().filename().string()[0] != '.');
  CHECK(frameBytes(run) == frameBytes(base / "one-machine"));
  CHECK(readFile(run / "bank.mp4") == readFile(base / "one-machine" / "bank.mp4"));
}

TEST_CASE("a task that fails for good fails its scene: status and wait name the task and its log") {
  useTestCluster();
  const fs::path base = scratchDir("farm-failed"), run = base / "bank";
  const auto r = submit(std::string(kBank) + " --frames 0:9 --chunks 2 --sbatch-arg=--hold" + kTiny + " --out " + shellPath(run));
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const auto record = farmRecord(run);
  // No plates job on the test cluster's one node. The animation is damaged before the render
  // tasks start: bad input, which no retry mends.
  REQUIRE(record.at("platesJob").is_null());
  std::ofstream(run / "animation.glb") << "not a glTF";
  slurmOutput("scontrol release " + record.at("renderJob").at("id").get<std::string>() + " " +
              record.at("muxJob").at("id").get<std::string>());
  const auto waited = animconvCommand("farm wait -q " + shellPath(run));
  INFO(waited.output);
  CHECK(waited.exitCode == 1);
  const std::regex named("bank: task [01] \\(frames [0-9]:[0-9]\\) failed: exit 2 on attempt 1 of 3 on [^;]+; log: (\\S+)");
  std::smatch m;
  REQUIRE(std::regex_search(waited.output, m, named));
  const std::string log = readFile(m[1].str());
  CHECK(log.find("not a readable glTF binary") != std::string::npos);
  CHECK(log.find("not retried") != std::string::npos);
  const auto status = animconvCommand("farm status " + shellPath(run));
  INFO(status.output);
  CHECK(status.exitCode == 1);
  CHECK(status.output.find("mux: failed") != std::string::npos);
  CHECK_FALSE(fs::exists(run / "bank.mp4"));
}

TEST_CASE("a plates task that fails fails its scene: the render tasks never run, and status and wait name its log") {
  useTestCluster();
  const fs::path run = scratchDir("farm-plates-failed") / "bank";
  const auto r = submit(std::string(kBank) + " --frames 0:9 --chunks 2 --plate-tasks 1 --sbatch-arg=--hold" + kTiny +
                        " --out " + shellPath(run));
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  CHECK(std::regex_search(r.output, std::regex("bank: plates job [0-9]+ \\(1 task\\), render job [0-9]+")));
  const auto record = farmRecord(run);
  // Damaged before anything runs: the plates task, which reads the animation first, fails.
  std::ofstream(run / "animation.glb") << "not a glTF";
  slurmOutput("scontrol release " + record.at("platesJob").at("id").get<std::string>() + " " +
              record.at("renderJob").at("id").get<std::string>() + " " + record.at("muxJob").at("id").get<std::string>());
  const auto waited = animconvCommand("farm wait -q " + shellPath(run));
  INFO(waited.output);
  CHECK(waited.exitCode == 1);
  const std::regex named("bank: plates task 0 failed: exit 2 on attempt 1 of 3 on [^;]+; log: (\\S+)");
  std::smatch m;
  REQUIRE(std::regex_search(waited.output, m, named));
  const std::string log = readFile(m[1].str());
  CHECK(log.find("not a readable glTF binary") != std::string::npos);
  CHECK(log.find("plates task 0 failed with exit 2 on attempt 1; not retried") != std::string::npos);
  const auto status = animconvCommand("farm status " + shellPath(run));
  INFO(status.output);
  CHECK(status.exitCode == 1);
  CHECK(status.output.find("plates: failed") != std::string::npos);
  CHECK(status.output.find("0 done, 2 failed; mux: failed") != std::string::npos);
  CHECK(status.output.find("plates task 0: failed, exit 2 on attempt 1 of 3") != std::string::npos);
  CHECK(status.output.find("task 0 (frames 0:4): failed, not run: a plates task failed") != std::string::npos);
  CHECK_FALSE(fs::exists(run / "farm" / "tasks" / "0.json"));  // no task started
  CHECK_FALSE(fs::exists(run / "bank.mp4"));
}

TEST_CASE("a clip drawn without set layers needs no still plate: no plates job") {
  useTestCluster();
  const fs::path run = scratchDir("farm-no-plates") / "bank";
  // At this size a set layer's per-sample part alone passes its budget (render/clip_frames.h);
  // two plates tasks asked for, so that it is the budget, not the one node, that leaves none.
  const auto r = submit(std::string(kBank) +
                        " --frames 0:9 --chunks 2 --plate-tasks 2 --sbatch-arg=--hold --resolution 7680x4320 --spp 1 --out " +
                        shellPath(run));
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const auto record = farmRecord(run);
  CHECK(record.at("platesJob").is_null());
  CHECK_FALSE(fs::exists(run / "farm" / "plates.sbatch"));
  for (const auto& arg : record.at("renderJob").at("sbatch")) CHECK(arg.get<std::string>().find("--dependency") != 0);
  CHECK(r.output.find("plates job") == std::string::npos);
  slurmOutput("scancel " + record.at("renderJob").at("id").get<std::string>() + " " +
              record.at("muxJob").at("id").get<std::string>());
}

TEST_CASE("a bad scene in a batch is refused at submit, and nothing is submitted") {
  useTestCluster();
  const fs::path base = scratchDir("farm-bad-scene");
  const auto r = submit(std::string(kBank) + " tests/data/bad-scenes/missing-name.json" + kTiny + " --out " + shellPath(base));
  INFO(r.output);
  CHECK(r.exitCode == 2);
  std::string expected = readFile("tests/data/bad-scenes/missing-name.expected");
  expected.erase(expected.find_last_not_of(" \n") + 1);
  CHECK(r.output.find(expected) != std::string::npos);
  CHECK_FALSE(fs::exists(base / "bank" / "farm.json"));
  CHECK(slurmOutput("squeue --noheader --states=all --format=%o").find(base.string()) == std::string::npos);
}

TEST_CASE("without sbatch, or with a controller that does not answer, submit fails at once and submits nothing") {
  useTestCluster();
  const fs::path base = scratchDir("farm-no-slurm");
  {
    const auto r = runCommand("PATH=/nonexistent " + animconvBinary() + " farm submit -q " + kBank + kTiny + " --out " +
                              shellPath(base / "no-sbatch"));
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK(r.output.find("sbatch not found") != std::string::npos);
    CHECK_FALSE(fs::exists(base / "no-sbatch" / "farm.json"));
  }
  // A controller that takes the connection and never answers: the test cluster's slurm.conf
  // pointed at a port that listens and says nothing, with Slurm's own timeout above ours.
  const int silent = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(silent, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  REQUIRE(::listen(silent, 64) == 0);
  socklen_t len = sizeof addr;
  ::getsockname(silent, reinterpret_cast<sockaddr*>(&addr), &len);
  std::string conf = readFile(testClusterConf());
  conf = std::regex_replace(conf, std::regex("SlurmctldPort=[0-9]+"), "SlurmctldPort=" + std::to_string(ntohs(addr.sin_port)));
  conf += "MessageTimeout=60\n";
  std::ofstream(base / "silent.conf") << conf;
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCommand("SLURM_CONF=" + shellPath(base / "silent.conf") + " " + animconvBinary() + " farm submit -q " +
                            kBank + kTiny + " --out " + shellPath(base / "silent"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::close(silent);
  INFO(r.output);
  CHECK(r.exitCode == 1);
  CHECK(r.output.find("sbatch did not answer within 10 s") != std::string::npos);
  CHECK(seconds < 30);
  CHECK_FALSE(fs::exists(base / "silent" / "farm.json"));
}
