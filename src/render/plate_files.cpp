#include "render/plate_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"

namespace animconv::render {

namespace {

constexpr std::string_view kMagic = "animconv still plate 2\n";
constexpr std::string_view kBandMagic = "animconv still plate band 1\n";

template <typename T>
void put(std::string& out, const T* data, size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

template <typename T>
bool read(std::ifstream& file, T* data, size_t count) {
  return static_cast<bool>(file.read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(count * sizeof(T))));
}

}  // namespace

// Beside the frames folder, not in it: what lists the frames (a user's tools, the mux) sees frames alone.
PlateFiles::PlateFiles(const std::filesystem::path& framesDir) : dir_(framesDir.parent_path() / "plates") {}

std::filesystem::path PlateFiles::pathFor(const std::string& settingsKey) const {
  return dir_ / fmt::format("{:016x}.plate", hashName(settingsKey));
}

std::filesystem::path PlateFiles::bandPathFor(const std::string& settingsKey, int first, int end) const {
  return dir_ / fmt::format("{:016x}.rows-{}-{}.plate", hashName(settingsKey), first, end);
}

int64_t PlateFiles::removeAllBut(const std::vector<std::string>& settingsKeys) const {
  // A plate's file and its bands all start with the key's hash.
  std::set<std::string> keep;
  for (const std::string& key : settingsKeys) keep.insert(fmt::format("{:016x}", hashName(key)));
  int64_t removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::filesystem::path name = entry.path().filename();
    // A temporary starts with '.' (core/atomic_file.h): its writer clears it.
    if (name.extension() != ".plate" || name.string()[0] == '.' || keep.count(name.string().substr(0, 16))) continue;
    std::error_code gone;
    removed += std::filesystem::remove(entry.path(), gone) ? 1 : 0;
  }
  return removed;
}

int64_t PlateFiles::removeTemporaries() const {
  int64_t removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    // ".<hash>.plate.tmp-<host>-<pid>" (core/atomic_file.h).
    const std::string name = entry.path().filename().string();
    if (name[0] != '.' || name.find(".plate.tmp-") == std::string::npos) continue;
    std::error_code gone;
    removed += std::filesystem::remove(entry.path(), gone) ? 1 : 0;
  }
  return removed;
}

// The file: the magic line, the key's length and the key, the pixel count and the samples
// per pixel, then the light, normal and depth arrays and the samples' distance and light
// arrays as the machine lays them out (a plate is a cache of this machine's
// renders, like the frames it serves).
namespace {

// A band's file is a plate's with its place in the plate after the key: the width and the
// first and end rows.
struct BandPlace {
  uint64_t width = 0, first = 0, end = 0;
};

std::string headerOf(const std::string& settingsKey, uint64_t pixels, uint64_t spp, const BandPlace* band) {
  std::string header(band ? kBandMagic : kMagic);
  const uint64_t keyBytes = settingsKey.size();
  put(header, &keyBytes, 1);
  header += settingsKey;
  if (band) {
    put(header, &band->width, 1);
    put(header, &band->first, 1);
    put(header, &band->end, 1);
  }
  put(header, &pixels, 1);
  put(header, &spp, 1);
  return header;
}

bool writePlate(const std::filesystem::path& path, const std::string& header, const StillPlate& plate) {
  auto bytesOf = [](const auto& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  };
  try {
    writeFileAtomic(path, {header, bytesOf(plate.light), bytesOf(plate.normal), bytesOf(plate.depth),
                           bytesOf(plate.sampleDistance), bytesOf(plate.sampleLight)});
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace

bool PlateFiles::save(const std::string& settingsKey, const StillPlate& plate) const {
  return writePlate(pathFor(settingsKey), headerOf(settingsKey, plate.pixels(), plate.samplesPerPixel(), nullptr), plate);
}

bool PlateFiles::saveBand(const std::string& settingsKey, int width, int first, int end, const StillPlate& band) const {
  const BandPlace place{static_cast<uint64_t>(width), static_cast<uint64_t>(first), static_cast<uint64_t>(end)};
  return writePlate(bandPathFor(settingsKey, first, end),
                    headerOf(settingsKey, band.pixels(), band.samplesPerPixel(), &place), band);
}

namespace {

// The file at `path`, past its header, if the header is the one a plate (or with `band`, a
// band) of `settingsKey`, `pixels` and `spp` has and the file is as long as such a plate.
std::optional<std::ifstream> openPlate(const std::filesystem::path& path, const std::string& settingsKey, size_t pixels,
                                       size_t spp, const BandPlace* band = nullptr) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) return std::nullopt;
  const auto size = static_cast<uint64_t>(file.tellg());
  file.seekg(0);
  const std::string expected = headerOf(settingsKey, pixels, spp, band);
  std::string header(expected.size(), '\0');
  if (!read(file, header.data(), header.size()) || header != expected) return std::nullopt;
  if (size != header.size() + StillPlate::bytesFor(pixels, spp)) return std::nullopt;  // cut short or grown
  return file;
}

// Read straight into the plate's arrays (tens of megabytes): through a string first, the
// copy and its pages cost more than the read.
bool readArrays(std::ifstream& file, StillPlate& plate) {
  const size_t pixels = plate.pixels(), spp = plate.samplesPerPixel();
  return read(file, plate.light.data(), pixels) && read(file, plate.normal.data(), pixels) &&
         read(file, plate.depth.data(), pixels) && read(file, plate.sampleDistance.data(), pixels * spp) &&
         read(file, plate.sampleLight.data(), pixels * spp);
}

}  // namespace

// Whether the band file of rows first..end-1 is whole and of this key, width and spp.
bool PlateFiles::bandUsable(const std::string& settingsKey, int width, int first, int end, size_t spp) const {
  const BandPlace place{static_cast<uint64_t>(width), static_cast<uint64_t>(first), static_cast<uint64_t>(end)};
  return openPlate(bandPathFor(settingsKey, first, end), settingsKey,
                   static_cast<size_t>(width) * static_cast<size_t>(end - first), spp, &place)
      .has_value();
}

// The usable bands on disk whose rows tile rows 0..height-1, first to last: one chain through
// the band files of this key's hash ("<hash>.rows-<first>-<end>.plate"), any of them, since
// plates tasks of runs with other shares may have left bands of other heights. Empty when
// none reaches the last row.
std::vector<std::pair<int, int>> PlateFiles::bandsOf(const std::string& settingsKey, int width, int height,
                                                     size_t spp) const {
  const std::string prefix = fmt::format("{:016x}.rows-", hashName(settingsKey));
  std::map<int, std::vector<int>> ends;  // first row -> the ends of the bands from it
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    int first = 0, end = 0;
    char tail[8] = {};
    if (name.rfind(prefix, 0) != 0 ||
        std::sscanf(name.c_str() + prefix.size(), "%d-%d%7s", &first, &end, tail) != 3 ||
        std::string_view(tail) != ".plate" || first < 0 || end <= first || end > height)
      continue;
    ends[first].push_back(end);
  }
  // The longest usable band first from each row: the fewest files.
  std::vector<std::pair<int, int>> chain;
  std::set<int> deadEnds;
  std::function<bool(int)> reach = [&](int row) {
    if (row == height) return true;
    if (deadEnds.count(row) || !ends.count(row)) return false;
    std::vector<int> options = ends[row];
    std::sort(options.rbegin(), options.rend());
    for (int end : options) {
      if (!bandUsable(settingsKey, width, row, end, spp)) continue;
      chain.emplace_back(row, end);
      if (reach(end)) return true;
      chain.pop_back();
    }
    deadEnds.insert(row);
    return false;
  };
  if (!reach(0)) chain.clear();
  return chain;
}

bool PlateFiles::has(const std::string& settingsKey, int width, int height, size_t spp) const {
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  return openPlate(pathFor(settingsKey), settingsKey, pixels, spp) || !bandsOf(settingsKey, width, height, spp).empty();
}

bool PlateFiles::hasBand(const std::string& settingsKey, int width, int height, int first, int end, size_t spp) const {
  return bandUsable(settingsKey, width, first, end, spp) || has(settingsKey, width, height, spp);
}

std::shared_ptr<const StillPlate> PlateFiles::load(const std::string& settingsKey, int width, int height,
                                                   size_t spp) const {
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (std::optional<std::ifstream> file = openPlate(pathFor(settingsKey), settingsKey, pixels, spp)) {
    auto plate = std::make_shared<StillPlate>(pixels, spp);
    return readArrays(*file, *plate) ? plate : nullptr;
  }
  const auto bands = bandsOf(settingsKey, width, height, spp);
  if (bands.empty()) return nullptr;
  auto plate = std::make_shared<StillPlate>(pixels, spp);
  for (const auto& [first, end] : bands) {
    const size_t bandPixels = static_cast<size_t>(width) * static_cast<size_t>(end - first);
    const BandPlace place{static_cast<uint64_t>(width), static_cast<uint64_t>(first), static_cast<uint64_t>(end)};
    std::optional<std::ifstream> file =
        openPlate(bandPathFor(settingsKey, first, end), settingsKey, bandPixels, spp, &place);
    StillPlate band(bandPixels, spp);
    if (!file || !readArrays(*file, band)) return nullptr;
    plate->place(band, static_cast<size_t>(first) * static_cast<size_t>(width));
  }
  return plate;
}

}  // namespace animconv::render
