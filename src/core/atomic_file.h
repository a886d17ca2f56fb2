#pragma once
// Outputs are written to a temporary name beside the target and renamed when complete,
// so a killed or failed stage never leaves a half-written file at the output path.
#include <filesystem>
#include <string_view>

namespace animconv {

// A temporary path beside `target` ("x.json" -> ".x.json.tmp-<pid>"): rename it into place
// with commit(); the destructor removes it if it was never committed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Writes bytes atomically, creating parent folders.
void writeFileAtomic(const std::filesystem::path& target, std::string_view bytes);

// Reads a whole file; throws Error naming the file when it cannot.
std::string readFile(const std::filesystem::path& path);

}  // namespace animconv
