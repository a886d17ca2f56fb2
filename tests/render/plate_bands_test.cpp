// A still plate traced in bands of rows, as a farm's plates tasks trace it between them
// (render/plate_pass.h, docs/farm.md): the bands side by side are the whole plate's bytes,
// and plates/ gives the whole plate from any bands that tile its rows.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "render/integrator.h"
#include "render/lights.h"
#include "render/plate_files.h"
#include "render/set_layer.h"
#include "render/still_plate.h"
#include "synthetic_clip.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::render;
namespace fs = std::filesystem;

namespace {

bool samePlate(const StillPlate& a, const StillPlate& b) {
  return a.light == b.light && a.normal == b.normal && a.depth == b.depth && a.sampleDistance == b.sampleDistance &&
         a.sampleLight == b.sampleLight;
}

}  // namespace

TEST_CASE("a still plate traced in bands of rows is the whole plate's bytes, read back from its bands", "[render]") {
  test::SyntheticWorld synthetic("render-plate-bands");
  FrameSettings s;
  s.width = 64, s.height = 36, s.spp = 4, s.seed = synthetic.scene.seed;
  const CameraRig camera = synthetic.camera(static_cast<float>(s.width) / static_cast<float>(s.height));
  const LightRig lights = lightsFor(synthetic.scene);
  const auto whole = traceStillPlate(synthetic.world, camera, lights, s);

  // Three bands of uneven heights, placed side by side.
  StillPlate placed(64 * 36, 4);
  const std::vector<std::pair<int, int>> bands{{0, 5}, {5, 24}, {24, 36}};
  const fs::path frames = test::scratchDir("render-plate-band-files") / "frames";
  const PlateFiles files(frames);
  const std::string key = "the settings of a test camera";
  for (const auto& [first, end] : bands) {
    const auto band = traceStillPlateRows(synthetic.world, camera, lights, s, first, end);
    REQUIRE(band->pixels() == static_cast<size_t>(64 * (end - first)));
    placed.place(*band, static_cast<size_t>(first) * 64);
    REQUIRE(files.saveBand(key, 64, first, end, *band));
  }
  CHECK(samePlate(placed, *whole));

  // plates/ holds no whole plate, but its bands tile the rows: load joins them.
  CHECK_FALSE(fs::exists(files.pathFor(key)));
  REQUIRE(files.has(key, 64, 36, 4));
  const auto loaded = files.load(key, 64, 36, 4);
  REQUIRE(loaded);
  CHECK(samePlate(*loaded, *whole));
  CHECK(files.hasBand(key, 64, 36, 5, 24, 4));
  CHECK(files.hasBand(key, 64, 36, 5, 20, 4));  // no such band, but the plate is there: a pass of other shares resumes
  CHECK_FALSE(files.has(key, 64, 36, 2));        // other samples per pixel
  CHECK_FALSE(files.has("another key", 64, 36, 4));

  // Bands of another cut (a plates array of other shares) that overlap these still leave a
  // tiling; a missing band leaves none, and a band cut short is not used.
  REQUIRE(files.saveBand(key, 64, 0, 24, *traceStillPlateRows(synthetic.world, camera, lights, s, 0, 24)));
  fs::remove(files.bandPathFor(key, 5, 24));
  REQUIRE(files.has(key, 64, 36, 4));
  CHECK(samePlate(*files.load(key, 64, 36, 4), *whole));
  fs::remove(files.bandPathFor(key, 24, 36));
  CHECK_FALSE(files.has(key, 64, 36, 4));
  CHECK_FALSE(files.load(key, 64, 36, 4));
  CHECK(files.hasBand(key, 64, 36, 0, 24, 4));
  CHECK_FALSE(files.hasBand(key, 64, 36, 5, 20, 4));
  REQUIRE(files.saveBand(key, 64, 24, 36, *traceStillPlateRows(synthetic.world, camera, lights, s, 24, 36)));
  const fs::path last = files.bandPathFor(key, 24, 36);
  fs::resize_file(last, fs::file_size(last) - 4);
  CHECK_FALSE(files.has(key, 64, 36, 4));
  CHECK_FALSE(files.load(key, 64, 36, 4));

  // A band of every row stands for the plate; and a band cut short is passed over for
  // another chain of bands when there is one.
  const std::string alone = "a key whose plate is one band";
  REQUIRE(files.saveBand(alone, 64, 0, 36, *whole));
  CHECK(files.has(alone, 64, 36, 4));
  CHECK(files.hasBand(alone, 64, 36, 0, 36, 4));
  CHECK(samePlate(*files.load(alone, 64, 36, 4), *whole));
  REQUIRE(files.saveBand(alone, 64, 0, 12, *traceStillPlateRows(synthetic.world, camera, lights, s, 0, 12)));
  REQUIRE(files.saveBand(alone, 64, 12, 36, *traceStillPlateRows(synthetic.world, camera, lights, s, 12, 36)));
  fs::resize_file(files.bandPathFor(alone, 0, 36), 100);
  REQUIRE(files.has(alone, 64, 36, 4));
  CHECK(samePlate(*files.load(alone, 64, 36, 4), *whole));

  // A whole plate is read before any band; the bands of plates that are not kept go.
  REQUIRE(files.save(key, *whole));
  CHECK(samePlate(*files.load(key, 64, 36, 4), *whole));
  REQUIRE(files.saveBand("a stale key", 64, 0, 36, *whole));
  CHECK(files.removeAllBut({key}) == 4);  // the stale band and the three of `alone`
  CHECK(fs::exists(files.bandPathFor(key, 0, 24)));
  CHECK_FALSE(fs::exists(files.bandPathFor("a stale key", 0, 36)));
}
