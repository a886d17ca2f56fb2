#include "render/plate_files.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"

namespace animconv::render {

namespace {

constexpr std::string_view kMagic = "animconv still plate 1\n";

template <typename T>
void put(std::string& out, const T* data, size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

template <typename T>
bool take(const std::string& in, size_t& at, T* data, size_t count) {
  const size_t bytes = count * sizeof(T);
  if (in.size() - at < bytes) return false;
  std::memcpy(data, in.data() + at, bytes);
  at += bytes;
  return true;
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

// The file: the magic line, the key's length and the key, the pixel count, then the light,
// normal and depth arrays as the machine lays them out (a plate is a cache of this machine's
// renders, like the frames it serves).
bool PlateFiles::save(const std::string& settingsKey, const StillPlate& plate) const {
  std::string out(kMagic);
  const uint64_t keyBytes = settingsKey.size(), pixels = plate.depth.size();
  put(out, &keyBytes, 1);
  out += settingsKey;
  put(out, &pixels, 1);
  put(out, plate.light.data(), plate.light.size());
  put(out, plate.normal.data(), plate.normal.size());
  put(out, plate.depth.data(), plate.depth.size());
  try {
    writeFileAtomic(pathFor(settingsKey), out);
  } catch (const Error&) {
    return false;
  }
  return true;
}

std::shared_ptr<const StillPlate> PlateFiles::load(const std::string& settingsKey, size_t pixels) const {
  std::ifstream file(pathFor(settingsKey), std::ios::binary);
  if (!file) return nullptr;
  const std::string in((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (in.compare(0, kMagic.size(), kMagic) != 0) return nullptr;
  size_t at = kMagic.size();
  uint64_t keyBytes = 0, count = 0;
  if (!take(in, at, &keyBytes, 1) || in.size() - at < keyBytes || in.compare(at, keyBytes, settingsKey) != 0 ||
      keyBytes != settingsKey.size())
    return nullptr;
  at += keyBytes;
  if (!take(in, at, &count, 1) || count != pixels) return nullptr;
  auto plate = std::make_shared<StillPlate>(pixels);
  if (!take(in, at, plate->light.data(), pixels) || !take(in, at, plate->normal.data(), pixels) ||
      !take(in, at, plate->depth.data(), pixels) || at != in.size())
    return nullptr;
  return plate;
}

}  // namespace animconv::render
