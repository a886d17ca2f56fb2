#include "render/plate_files.h"

#include <fmt/format.h>

#include <fstream>
#include <optional>
#include <set>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"

namespace animconv::render {

namespace {

constexpr std::string_view kMagic = "animconv still plate 2\n";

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

int64_t PlateFiles::removeAllBut(const std::vector<std::string>& settingsKeys) const {
  std::set<std::filesystem::path> keep;
  for (const std::string& key : settingsKeys) keep.insert(pathFor(key).filename());
  int64_t removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::filesystem::path name = entry.path().filename();
    // A temporary starts with '.' (core/atomic_file.h): its writer clears it.
    if (name.extension() != ".plate" || name.string()[0] == '.' || keep.count(name)) continue;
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
bool PlateFiles::save(const std::string& settingsKey, const StillPlate& plate) const {
  std::string header(kMagic);
  const uint64_t keyBytes = settingsKey.size(), pixels = plate.pixels(), spp = plate.samplesPerPixel();
  put(header, &keyBytes, 1);
  header += settingsKey;
  put(header, &pixels, 1);
  put(header, &spp, 1);
  auto bytesOf = [](const auto& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  };
  try {
    writeFileAtomic(pathFor(settingsKey), {header, bytesOf(plate.light), bytesOf(plate.normal), bytesOf(plate.depth),
                                           bytesOf(plate.sampleDistance), bytesOf(plate.sampleLight)});
  } catch (const Error&) {
    return false;
  }
  return true;
}

namespace {

// The file at `path`, past its header, if the header is the one a plate of `settingsKey`,
// `pixels` and `spp` has and the file is as long as such a plate.
std::optional<std::ifstream> openPlate(const std::filesystem::path& path, const std::string& settingsKey, size_t pixels,
                                       size_t spp) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) return std::nullopt;
  const auto size = static_cast<uint64_t>(file.tellg());
  file.seekg(0);
  std::string magic(kMagic.size(), '\0'), key;
  uint64_t keyBytes = 0, count = 0, samples = 0;
  if (!read(file, magic.data(), magic.size()) || magic != kMagic || !read(file, &keyBytes, 1) ||
      keyBytes != settingsKey.size())
    return std::nullopt;
  key.resize(keyBytes);
  if (!read(file, key.data(), key.size()) || key != settingsKey || !read(file, &count, 1) || count != pixels ||
      !read(file, &samples, 1) || samples != spp)
    return std::nullopt;
  const uint64_t header = kMagic.size() + 3 * sizeof(uint64_t) + keyBytes;
  if (size != header + StillPlate::bytesFor(pixels, spp)) return std::nullopt;  // cut short or grown
  return file;
}

}  // namespace

bool PlateFiles::has(const std::string& settingsKey, size_t pixels, size_t spp) const {
  return openPlate(pathFor(settingsKey), settingsKey, pixels, spp).has_value();
}

// Read straight into the plate's arrays (tens of megabytes): through a string first, the
// copy and its pages cost more than the read.
std::shared_ptr<const StillPlate> PlateFiles::load(const std::string& settingsKey, size_t pixels, size_t spp) const {
  std::optional<std::ifstream> file = openPlate(pathFor(settingsKey), settingsKey, pixels, spp);
  if (!file) return nullptr;
  auto plate = std::make_shared<StillPlate>(pixels, spp);
  if (!read(*file, plate->light.data(), pixels) || !read(*file, plate->normal.data(), pixels) ||
      !read(*file, plate->depth.data(), pixels) || !read(*file, plate->sampleDistance.data(), pixels * spp) ||
      !read(*file, plate->sampleLight.data(), pixels * spp))
    return nullptr;
  return plate;
}

}  // namespace animconv::render
