#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "core/error.h"

namespace animconv {

namespace fs = std::filesystem;

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || !name[0]) return "host";
  return name;
}

// The open batch's queue: temporaries to rename, and outputs to remove, in order.
struct BatchQueue {
  std::mutex mutex;
  bool open = false;
  std::vector<std::pair<fs::path, fs::path>> renames;  // temporary -> target
  std::vector<fs::path> removals;
  std::vector<fs::path> createdFolders;  // removed again, when empty, if the batch fails
};
BatchQueue& batch() {
  static BatchQueue q;
  return q;
}

void renameInto(const fs::path& temp, const fs::path& target) {
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw Error("cannot write " + target.string() + ": " + ec.message());
  }
}

}  // namespace

// Creates `folder` and the parents it lacks; an open batch remembers them, so that a failed
// stage leaves no empty folder behind either.
void createFolders(const fs::path& folder) {
  std::vector<fs::path> missing;
  for (fs::path f = folder; !f.empty() && !fs::exists(f); f = f.parent_path()) {
    missing.push_back(f);
    if (f == f.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot make the folder " + folder.string() + ": " + ec.message());
  BatchQueue& q = batch();
  std::lock_guard<std::mutex> lock(q.mutex);
  if (q.open) q.createdFolders.insert(q.createdFolders.end(), missing.begin(), missing.end());
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) createFolders(target_.parent_path());
  static const std::string suffix = ".tmp-" + hostName() + "-" + std::to_string(::getpid());
  temp_ = target_.parent_path() / ("." + target_.filename().string() + suffix);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  {
    BatchQueue& q = batch();
    std::lock_guard<std::mutex> lock(q.mutex);
    if (q.open) {
      q.renames.emplace_back(temp_, target_);
      committed_ = true;
      return;
    }
  }
  renameInto(temp_, target_);
  committed_ = true;
}

OutputBatch::OutputBatch() {
  BatchQueue& q = batch();
  std::lock_guard<std::mutex> lock(q.mutex);
  if (q.open) throw Error("internal: an output batch is already open");
  q.open = true;
}

OutputBatch::~OutputBatch() {
  BatchQueue& q = batch();
  std::lock_guard<std::mutex> lock(q.mutex);
  std::error_code ec;
  for (const auto& [temp, target] : q.renames) fs::remove(temp, ec);
  for (const auto& folder : q.createdFolders)  // deepest first
    if (fs::is_empty(folder, ec)) fs::remove(folder, ec);
  q.renames.clear();
  q.removals.clear();
  q.createdFolders.clear();
  q.open = false;
}

void OutputBatch::commit() {
  BatchQueue& q = batch();
  std::lock_guard<std::mutex> lock(q.mutex);
  // Renames need no space: once every temporary is written, these do not fail for a full disk.
  while (!q.renames.empty()) {
    auto [temp, target] = q.renames.front();
    q.renames.erase(q.renames.begin());
    renameInto(temp, target);
  }
  std::error_code ec;
  for (const auto& path : q.removals) fs::remove(path, ec);
  q.removals.clear();
  q.createdFolders.clear();
  q.open = false;
}

void removeOutput(const fs::path& path) {
  BatchQueue& q = batch();
  std::lock_guard<std::mutex> lock(q.mutex);
  if (q.open) {
    q.removals.push_back(path);
    return;
  }
  std::error_code ec;
  fs::remove(path, ec);
}

void writeFileAtomic(const fs::path& target, std::string_view bytes) { writeFileAtomic(target, std::vector{bytes}); }

void writeFileAtomic(const fs::path& target, const std::vector<std::string_view>& parts) {
  AtomicFile file(target);
  const auto fail = [&](int e) { throw Error("cannot write " + target.string() + ": " + std::strerror(e)); };
  const int fd = ::open(file.tempPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(errno);
  for (const std::string_view bytes : parts) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = n < 0 ? errno : ENOSPC;
        ::close(fd);
        fail(e);
      }
      done += static_cast<size_t>(n);
    }
  }
  if (::close(fd) != 0) fail(errno);  // NFS reports some write errors only here
  file.commit();
}

void removeStaleTemporaries(const fs::path& target) {
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const std::string prefix = "." + target.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path(), ec);
}

std::string readFile(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) throw InputError(path.string() + ": not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace animconv
