// A run killed while it renders leaves no MP4 and, run again, finishes from the frames it
// had: the same frames and the same MP4 bytes as a run never interrupted.
#include <catch2/catch.hpp>

#include "core/atomic_file.h"

#include <map>

#include "bank_clip.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

std::map<std::string, fs::file_time_type> framesIn(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> frames;
  if (!fs::is_directory(dir)) return frames;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png" && e.path().filename().string()[0] != '.')
      frames[e.path().filename().string()] = e.last_write_time();
  return frames;
}


}  // namespace

TEST_CASE("a run killed midway and run again gives the frames of an uninterrupted run") {
  const fs::path base = test::scratchDir("pipeline-resume");
  const std::string args = std::string("run ") + test::kBankScene + " -q --resolution 320x180 --spp 1 --frames 0:44";
  const fs::path whole = base / "whole", killed = base / "killed";
  {
    const auto r = test::animconv(args, whole);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }

  // SIGKILL, which nothing can catch, once five frames are on disk.
  const std::string script = test::animconvBinary() + " " + args + " --out " + test::shellQuoted(killed) +
                             " & pid=$!; while [ \"$(ls " + test::shellQuoted(killed / "frames") +
                             " 2>/dev/null | grep -c png)\" -lt 5 ] && kill -0 $pid 2>/dev/null; do sleep 0.02; done;"
                             " kill -KILL $pid 2>/dev/null; wait $pid; true";
  test::runCommand("bash -c " + test::shellQuoted(script));
  const auto before = framesIn(killed / "frames");
  INFO(before.size() << " frames were on disk when the run was killed");
  REQUIRE(before.size() >= 5);
  REQUIRE(before.size() < 45);  // killed midway, not after the render
  CHECK_FALSE(fs::exists(killed / "bank.mp4"));

  const auto r = test::animconv(args, killed);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  const auto after = framesIn(killed / "frames");
  REQUIRE(after.size() == 45);
  for (const auto& [name, time] : before) CHECK(after.at(name) == time);  // kept, not rendered again
  for (const auto& [name, time] : after) CHECK(readFile(killed / "frames" / name) == readFile(whole / "frames" / name));
  // And the same MP4, byte for byte: run encodes in a fresh process, so libx264's reads of
  // memory it never wrote find the same zeroed pages every time (docs/video.md).
  CHECK(fs::file_size(killed / "bank.mp4") > 0);
  CHECK(readFile(killed / "bank.mp4") == readFile(whole / "bank.mp4"));
  // A standalone mux of the same frames, in a fresh process, writes those bytes too.
  const std::string fromRun = readFile(whole / "bank.mp4");
  const auto mux = test::animconv(std::string("mux ") + test::kBankScene + " -q --frames 0:44", whole);
  INFO(mux.output);
  REQUIRE(mux.exitCode == 0);
  CHECK(readFile(whole / "bank.mp4") == fromRun);
  // A mux waiting for frames from run that never come fails with one message and no MP4.
  fs::remove(whole / "bank.mp4");
  const auto starved = test::runCommand(test::animconvBinary() + " mux " + test::kBankScene +
                                        " -q --frames 0:44 --frames-from-stdin --out " + test::shellQuoted(whole) +
                                        " < /dev/null");
  INFO(starved.output);
  CHECK(starved.exitCode == 1);
  CHECK(starved.output.find("the run stopped handing over frames before frame 0") != std::string::npos);
  CHECK_FALSE(fs::exists(whole / "bank.mp4"));
}
