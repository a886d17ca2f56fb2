#include "core/run_folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace animconv {

namespace fs = std::filesystem;

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "this host";
  return name;
}

// The holder an exclusive lock's owner wrote into the lock file; empty for shared holders.
std::string holderOf(int fd) {
  char text[512] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string s(text, n > 0 ? static_cast<size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
  return s;
}

// The lock a parent process handed over through its environment, when it is this folder's.
int inheritedLock(const fs::path& lockFile) {
  const char* value = std::getenv(RunFolderLock::kInheritedFdVariable);
  if (!value) return -1;
  int fd = -1;
  if (std::from_chars(value, value + std::strlen(value), fd).ec != std::errc() || fd < 0) return -1;
  struct stat held {}, here {};
  if (::fstat(fd, &held) != 0 || ::stat(lockFile.c_str(), &here) != 0) return -1;
  if (held.st_dev != here.st_dev || held.st_ino != here.st_ino) return -1;
  return fd;
}

[[noreturn]] void cannotWrite(const fs::path& folder, const std::string& why) {
  throw Error("cannot write into the run folder " + folder.string() + ": " + why);
}

}  // namespace

fs::path RunFolderLock::lockFile(const fs::path& folder) { return folder / ".animconv.lock"; }

RunFolderLock::RunFolderLock(const fs::path& folder, Mode mode, const std::string& holder) : mode_(mode) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) cannotWrite(folder, ec.message());
  const fs::path file = lockFile(folder);
  if (const int fd = inheritedLock(file); fd >= 0) {
    fd_ = fd;
    inherited_ = true;
    return;
  }
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) cannotWrite(folder, std::strerror(errno));
  const int how = mode == Mode::Exclusive ? LOCK_EX : LOCK_SH;
  while (::flock(fd_, how | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int e = errno;
    std::string who = e == EWOULDBLOCK ? holderOf(fd_) : std::string();
    ::close(fd_);
    fd_ = -1;
    if (e != EWOULDBLOCK) throw Error("cannot lock the run folder " + folder.string() + ": " + std::strerror(e));
    if (who.empty()) who = "one or more 'animconv render' processes";
    throw Error(folder.string() + " is in use: " + who +
                " is writing it; wait until it ends, or give this command another --out");
  }
  if (mode == Mode::Exclusive) {
    // Only for others' messages: a failed write (a full disk) leaves the text out, no more.
    const std::string text = holder + " (pid " + std::to_string(::getpid()) + " on " + hostName() + ")\n";
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
      [[maybe_unused]] int ignored = ::ftruncate(fd_, 0);
    }
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ < 0 || inherited_) return;
  // The file stays, empty, for the next holder: removing it could let two processes lock two
  // different files of one name.
  if (mode_ == Mode::Exclusive) [[maybe_unused]] int ignored = ::ftruncate(fd_, 0);
  ::close(fd_);  // releases the lock
}

int RunFolderLock::inheritableFd() const {
  const int fd = ::fcntl(fd_, F_DUPFD, 3);  // F_DUPFD leaves close-on-exec off
  if (fd < 0) throw Error(std::string("cannot pass the run folder's lock on: ") + std::strerror(errno));
  return fd;
}

}  // namespace animconv
