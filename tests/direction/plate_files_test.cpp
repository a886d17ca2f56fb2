// Still plates on disk (render/plate_files.h): a render writes each camera's plate beside the
// frames, a later render of that camera reads it instead of tracing it, and its frames are the
// bytes of a render that traced the plate; a damaged or foreign plate file is not used.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bank_run.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

nlohmann::json render(const fs::path& dir, const std::string& frames) {
  const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 2 --frames " + frames +
                                      " --report " + (dir / "render-report.json").string(),
                                  dir);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  return nlohmann::json::parse(bytesOf(dir / "render-report.json"));
}

std::vector<fs::path> plateFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir / "plates"))
    for (const auto& e : fs::directory_iterator(dir / "plates"))
      if (e.path().filename().string()[0] != '.') out.push_back(e.path());  // not a temporary
  return out;
}

}  // namespace

TEST_CASE("a render reads the still plate an earlier render of its camera wrote, with the same frame bytes",
          "[direction][render]") {
  const fs::path fresh = test::copyOfDirectedBankRun("plates-fresh");
  const fs::path again = test::copyOfDirectedBankRun("plates-again");
  const auto first = render(fresh, "0:2");
  CHECK(first["stillPlatesRead"] == 0);
  const auto plates = plateFiles(fresh);
  REQUIRE(plates.size() == 1);

  // The same frames in another folder that holds the plate: read, not traced, the same bytes.
  fs::create_directories(again / "plates");
  fs::copy_file(plates.front(), again / "plates" / plates.front().filename());
  const auto second = render(again, "0:2");
  CHECK(second["stillPlatesRead"] == 1);
  for (const char* f : {"00000.png", "00001.png", "00002.png"}) {
    INFO(f);
    CHECK(bytesOf(again / "frames" / f) == bytesOf(fresh / "frames" / f));
  }

  // A damaged plate (cut short) is traced again and written whole; the frames do not change.
  const fs::path damaged = test::copyOfDirectedBankRun("plates-damaged");
  fs::create_directories(damaged / "plates");
  const std::string whole = bytesOf(plates.front());
  {
    std::ofstream out(damaged / "plates" / plates.front().filename(), std::ios::binary);
    out << whole.substr(0, whole.size() / 2);
  }
  const auto third = render(damaged, "0:2");
  CHECK(third["stillPlatesRead"] == 0);
  CHECK(bytesOf(damaged / "plates" / plates.front().filename()) == whole);
  CHECK(bytesOf(damaged / "frames" / "00001.png") == bytesOf(fresh / "frames" / "00001.png"));

  // Other settings (more samples) are another plate, not this one; and the plate of the old
  // settings, as stale as frames of them would be, is removed, a stale temporary left to its writer.
  fs::remove_all(again / "frames");  // its plate stays
  { std::ofstream(again / "plates" / ".0123456789abcdef.plate.tmp-host-1") << "half a plate"; }
  const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 4 --frames 0:0 --report " +
                                      (again / "render-report.json").string(),
                                  again);
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(bytesOf(again / "render-report.json"))["stillPlatesRead"] == 0);
  const auto now = plateFiles(again);
  REQUIRE(now.size() == 1);
  CHECK(now.front().filename() != plates.front().filename());
  CHECK(fs::exists(again / "plates" / ".0123456789abcdef.plate.tmp-host-1"));
  // A render of a few frames keeps the plates of the clip's other shots, which a farm's
  // other tasks read.
  const auto& shots = test::bankRun().shots;
  REQUIRE(shots.shots.size() >= 2);
  const std::string cut = std::to_string(shots.shots[1].first);
  REQUIRE(test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 4 --frames " + cut + ":" + cut,
                           again).exitCode == 0);
  CHECK(plateFiles(again).size() == 2);
  REQUIRE(test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 4 --frames 0:0", again).exitCode == 0);
  CHECK(plateFiles(again).size() == 2);
}

TEST_CASE("render --plates-only traces every shot's plate and no frame: a render of those frames then traces none",
          "[direction][render]") {
  // The last frame of the first shot and the first of the second: two cameras.
  const auto& shots = test::bankRun().shots;
  REQUIRE(shots.shots.size() >= 2);
  const int64_t cut = shots.shots[1].first;
  const std::string frames = std::to_string(cut - 1) + ":" + std::to_string(cut);
  const bool oneCamera = shots.shots[0].position == shots.shots[1].position &&
                         shots.shots[0].target == shots.shots[1].target &&
                         shots.shots[0].fovDegrees == shots.shots[1].fovDegrees;
  const int64_t cameras = oneCamera ? 1 : 2;

  const fs::path dir = test::copyOfDirectedBankRun("plates-pass");
  const auto platesOnly = [&dir, &frames] {
    const auto r = test::animconvIn("render scenes/bank.json --resolution 96x54 --spp 2 --plates-only --frames " +
                                        frames + " --report " + (dir / "plates-report.json").string(),
                                    dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("still plates traced") != std::string::npos);
    return nlohmann::json::parse(bytesOf(dir / "plates-report.json"));
  };
  const auto pass = platesOnly();
  CHECK(pass["stillPlatesTraced"] == cameras);
  CHECK(pass["stillPlatesExisted"] == 0);
  CHECK(plateFiles(dir).size() == static_cast<size_t>(cameras));
  CHECK_FALSE(fs::exists(dir / "frames" / (fmt::format("{:05d}.png", cut))));

  // The frames read every plate and trace none, and are the bytes of a render that traced them.
  const auto drawn = render(dir, frames);
  CHECK(drawn["rendered"] == 2);
  CHECK(drawn["stillPlatesTraced"] == 0);
  CHECK(drawn["stillPlatesRead"] == cameras);
  const fs::path traced = test::copyOfDirectedBankRun("plates-pass-traced");
  const auto itself = render(traced, frames);
  CHECK(itself["stillPlatesTraced"] == cameras);
  for (const int64_t f : {cut - 1, cut}) {
    const std::string name = fmt::format("{:05d}.png", f);
    INFO(name);
    CHECK(bytesOf(dir / "frames" / name) == bytesOf(traced / "frames" / name));
  }

  // Run again, the pass finds them all.
  const auto again = platesOnly();
  CHECK(again["stillPlatesTraced"] == 0);
  CHECK(again["stillPlatesExisted"] == cameras);
}

TEST_CASE("render --plates-only --plate-share deals the plates' rows out: bands that a render reads as the plates",
          "[direction][render]") {
  // The first five shots: a cut back to a camera setup needs no plate of its own.
  const auto& shots = test::bankRun().shots;
  REQUIRE(shots.shots.size() >= 5);
  std::vector<const direction::Shot*> setups;
  for (size_t i = 0; i < 5; ++i) {
    const direction::Shot& s = shots.shots[i];
    const bool seen = std::any_of(setups.begin(), setups.end(), [&s](const direction::Shot* o) {
      return o->position == s.position && o->target == s.target && o->fovDegrees == s.fovDegrees;
    });
    if (!seen) setups.push_back(&s);
  }
  REQUIRE(setups.size() >= 2);
  const std::string frames = "0:" + std::to_string(shots.shots[4].last);

  const fs::path dir = test::copyOfDirectedBankRun("plates-share");
  const auto share = [&dir, &frames](const std::string& s) {
    const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --spp 2 --plates-only --frames " +
                                        frames + " --plate-share " + s + " --report " +
                                        (dir / "plates-report.json").string(),
                                    dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return nlohmann::json::parse(bytesOf(dir / "plates-report.json"));
  };
  // More shares than plates, as a plates array on more nodes than camera setups: the plates'
  // rows laid end to end in 2N + 1 even runs, each under half a plate, so every share
  // traces one band or two and no plate is whole in one.
  const size_t count = 2 * setups.size() + 1;
  int traced = 0;
  for (size_t i = 0; i < count; ++i) {
    const auto made = share(std::to_string(i) + "/" + std::to_string(count));
    CHECK(made["stillPlatesTraced"].get<int>() >= 1);
    CHECK(made["stillPlatesTraced"].get<int>() <= 2);
    traced += made["stillPlatesTraced"].get<int>();
  }
  CHECK(traced >= static_cast<int>(count));
  const auto files = plateFiles(dir);
  CHECK(static_cast<int>(files.size()) == traced);
  for (const fs::path& f : files) CHECK(f.filename().string().find(".rows-") != std::string::npos);
  // One share of all finds every plate there, in bands.
  const auto whole = share("0/1");
  CHECK(whole["stillPlatesTraced"] == 0);
  CHECK(whole["stillPlatesExisted"] == setups.size());

  // Frames of two camera setups drawn on the bands: every plate read, none traced, and the
  // bytes of frames whose render traced its plates itself.
  const fs::path itself = test::copyOfDirectedBankRun("plates-share-itself");
  for (const direction::Shot* setup : {setups[0], setups[1]}) {
    const std::string f = std::to_string(setup->first) + ":" + std::to_string(setup->first);
    INFO("frame " << f);
    const auto drawn = render(dir, f);
    CHECK(drawn["stillPlatesTraced"] == 0);
    CHECK(drawn["stillPlatesRead"] == 1);
    CHECK(render(itself, f)["stillPlatesTraced"] == 1);
    const std::string name = fmt::format("{:05d}.png", setup->first);
    CHECK(bytesOf(dir / "frames" / name) == bytesOf(itself / "frames" / name));
  }

  // A share that is not one, or one without --plates-only, is refused.
  for (const std::string bad : {"--plates-only --plate-share 2/2", "--plates-only --plate-share 0/0",
                                "--plates-only --plate-share 1", "--plate-share 0/2"}) {
    INFO(bad);
    const auto r = test::animconvIn("render scenes/bank.json --quiet --resolution 96x54 --frames 0:0 " + bad, dir);
    CHECK(r.exitCode == 2);
    CHECK(r.output.find("--plate-share") != std::string::npos);
  }
}
