// The farm's mux runs `animconv mux --verify-frames`: before it writes anything it checks that
// every frame of the clip is on disk and is this animation's, rendered at the run's size and
// samples (each PNG carries the key, render/frame_key.h). An incomplete or stale frame set is
// refused with the frame named; a complete one gives the bytes a plain mux gives.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <fstream>

#include "core/atomic_file.h"
#include "farm/farm_run.h"
#include "farm/run_status.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

constexpr const char* kBank = "scenes/bank.json";
const std::string kSize = " -q --frames 40:44 --resolution 64x36 --spp 1";

test::CommandResult runAnimconv(const std::string& args, const fs::path& out) {
  return test::runCommand(test::animconvBinary() + " " + args + " --out '" + out.string() + "'");
}

fs::path frame(const fs::path& run, int f) {
  char name[16];
  std::snprintf(name, sizeof name, "%05d.png", f);
  return run / "frames" / name;
}

// The mux of the farm's mux job, for this clip.
test::CommandResult verifiedMux(const fs::path& run) {
  return runAnimconv(std::string("mux ") + kBank + kSize + " --verify-frames", run);
}

// The scene with another shirt colour for Gilbert: another animation (its glTF materials
// differ), the same stage and render settings.
fs::path otherAnimationScene(const fs::path& dir) {
  std::string text = readFile(kBank);
  const std::string shirt = "\"shirt\": [0.20, 0.30, 0.55]";
  const size_t at = text.find(shirt);
  REQUIRE(at != std::string::npos);
  text.replace(at, shirt.size(), "\"shirt\": [0.5, 0.3, 0.2]");
  const fs::path path = dir / "bank-red-shirt.json";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// One run, then one damage at a time, each undone before the next: a section per damage
// would render the run again for each.
TEST_CASE("mux --verify-frames refuses a missing frame, a stale frame and a frame of another animation") {
  const fs::path base = test::scratchDir("farm-frame-check");
  const fs::path run = base / "run", mp4 = run / "bank.mp4";
  {
    const auto r = runAnimconv(std::string("run ") + kBank + kSize, run);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }
  const std::string runMp4 = readFile(mp4);
  const fs::path kept = base / "kept.png";
  auto refused = [&](int f, const std::string& why) {
    fs::remove(mp4);
    const auto r = verifiedMux(run);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK(r.output.find(frame(run, f).filename().string() + ": " + why) != std::string::npos);
    CHECK_FALSE(fs::exists(mp4));
    if (fs::exists(kept)) fs::copy_file(kept, frame(run, f), fs::copy_options::overwrite_existing);
  };

  {
    INFO("a complete frame set is encoded to the bytes of the run's own mux");
    fs::remove(mp4);
    const auto r = verifiedMux(run);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(readFile(mp4) == runMp4);
  }
  {
    INFO("a missing frame is named and nothing is written");
    fs::copy_file(frame(run, 42), kept);
    fs::remove(frame(run, 42));
    refused(42, "missing");
    fs::remove(kept);
  }
  {
    INFO("a frame rendered with other samples is named as stale");
    fs::copy_file(frame(run, 43), kept);
    const auto other = runAnimconv(std::string("render ") + kBank + " -q --frames 43:43 --resolution 64x36 --spp 2", run);
    REQUIRE(other.exitCode == 0);
    REQUIRE(readFile(frame(run, 43)) != readFile(kept));
    // The plain mux, without the check, encodes it.
    CHECK(runAnimconv(std::string("mux ") + kBank + kSize, run).exitCode == 0);
    CHECK(readFile(mp4) != runMp4);
    refused(43, "was rendered with other settings");
    fs::remove(kept);
  }
  {
    INFO("a frame of another animation is named");
    const fs::path other = base / "other";
    const auto o = runAnimconv("run " + otherAnimationScene(base).string() + kSize, other);
    INFO(o.output);
    REQUIRE(o.exitCode == 0);
    fs::copy_file(frame(run, 41), kept);
    fs::copy_file(frame(other, 41), frame(run, 41), fs::copy_options::overwrite_existing);
    refused(41, "shows another animation");
    fs::remove(kept);
  }
  {
    INFO("a picture that is not a rendered frame is named");
    fs::copy_file(frame(run, 40), kept);
    const std::string path = frame(run, 40).string();
    auto out = OIIO::ImageOutput::create(path);
    REQUIRE(out);
    REQUIRE(out->open(path, OIIO::ImageSpec(64, 36, 3, OIIO::TypeDesc::UINT8)));
    std::vector<unsigned char> grey(64 * 36 * 3, 128);
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, grey.data()));
    out->close();
    refused(40, "carries no frame key");
    fs::remove(kept);
  }
  {
    INFO("every frame restored: the check passes again, and what a killed render left of a plate it was writing goes");
    fs::remove(mp4);
    const fs::path plates = run / "plates";
    REQUIRE(fs::is_directory(plates));
    size_t whole = 0;
    for (const auto& e : fs::directory_iterator(plates)) whole += e.path().extension() == ".plate";
    REQUIRE(whole >= 1);
    std::ofstream(plates / ".0123456789abcdef.plate.tmp-node07-4242") << "half a plate";
    CHECK(verifiedMux(run).exitCode == 0);
    CHECK(readFile(mp4) == runMp4);
    CHECK_FALSE(fs::exists(plates / ".0123456789abcdef.plate.tmp-node07-4242"));
    size_t after = 0;
    for (const auto& e : fs::directory_iterator(plates)) after += e.path().extension() == ".plate";
    CHECK(after == whole);
  }
}

// `farm status` and `farm wait` count the frames on disk that are this run's from one
// listing of the frames folder, reading a frame's key only when its file is new (a rename
// puts a new inode in place): a stale frame put in place, a removed frame, a temporary and a
// name of another form all count as they are, not as they were.
TEST_CASE("the farm's frame count follows the folder: a stale frame put in place, a removed one, a temporary") {
  const fs::path base = test::scratchDir("farm-frame-count");
  const fs::path run = base / "run";
  {
    const auto r = runAnimconv(std::string("run ") + kBank + kSize, run);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }
  farm::FarmRun record;
  record.runDir = fs::absolute(run);
  record.scene = fs::absolute(kBank);
  record.width = 64, record.height = 36, record.spp = 1;
  record.first = 40, record.last = 44;
  farm::FrameCounter counter(record);
  CHECK(counter.count() == 5);

  // Frame 43 at 2 samples, rendered beside and renamed over the run's own, as a render would.
  const fs::path other = base / "other";
  fs::create_directories(other);
  for (const char* f : {"animation.glb", "shots.json", "speech.json", "score.json"}) fs::copy_file(run / f, other / f);
  REQUIRE(runAnimconv(std::string("render ") + kBank + " -q --frames 43:43 --resolution 64x36 --spp 2", other).exitCode == 0);
  const fs::path kept = base / "43.png";
  fs::copy_file(frame(run, 43), kept);
  fs::rename(frame(other, 43), frame(run, 43));
  CHECK(counter.count() == 4);
  fs::copy_file(kept, base / ".43.png");
  fs::rename(base / ".43.png", frame(run, 43));
  CHECK(counter.count() == 5);

  fs::rename(frame(run, 42), base / "42.png");
  CHECK(counter.count() == 4);
  // A temporary of frame 42 and a name that is not the renderer's count for nothing.
  fs::copy_file(base / "42.png", run / "frames" / ".00042.png.tmp-1");
  fs::copy_file(base / "42.png", run / "frames" / "0042.png");
  CHECK(counter.count() == 4);
  fs::rename(base / "42.png", frame(run, 42));
  CHECK(counter.count() == 5);
  // Frames outside the run's range are not its.
  record.last = 43;
  farm::FrameCounter shorter(record);
  CHECK(shorter.count() == 4);
}
