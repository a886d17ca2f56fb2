#include "test_support.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace animconv::test {

std::string animconvBinary() {
  const char* bin = std::getenv("ANIMCONV_BIN");
  if (!bin) throw std::runtime_error("ANIMCONV_BIN is not set; run the tests through ctest");
  return bin;
}

std::filesystem::path scratchDir(const std::string& name) {
  // Scratch folders live in the build tree (build/test-out), beside the binary under test,
  // so a test run leaves nothing in /tmp and a fresh build starts clean.
  const char* out = std::getenv("ANIMCONV_TEST_OUT");
  const char* bin = std::getenv("ANIMCONV_BIN");
  const std::filesystem::path base = out ? std::filesystem::path(out)
                                     : bin ? std::filesystem::path(bin).parent_path() / "test-out"
                                           : std::filesystem::temp_directory_path();
  // CTest runs every test case as its own process, several at once: the process id keeps
  // two cases that share a name from clearing each other's folder.
  std::filesystem::path dir = base / (name + "." + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {

// Points the process's stderr at a file while it lives, and back when it ends, even if the
// body throws (dup2 on the descriptor: stderr's stream keeps its unbuffered mode).
class StderrToFile {
 public:
  explicit StderrToFile(const std::filesystem::path& path) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (saved_ < 0 || fd < 0 || ::dup2(fd, STDERR_FILENO) < 0) throw std::runtime_error("cannot send stderr to a file");
    ::close(fd);
  }
  ~StderrToFile() {
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  StderrToFile(const StderrToFile&) = delete;
  StderrToFile& operator=(const StderrToFile&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

std::string stderrOf(const std::string& name, const std::function<void()>& body) {
  const std::filesystem::path path = scratchDir(name) / "stderr.txt";
  {
    StderrToFile redirect(path);
    body();
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

CommandResult runCommand(const std::string& commandLine) {
  CommandResult r;
  FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + commandLine);
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::map<std::string, std::string> folderContents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    if (entry.is_directory()) {
      files[name + "/"] = "";
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files[name] = bytes.str();
  }
  return files;
}

std::string folderChanges(const FolderContents& before, const FolderContents& after) {
  std::string changes;
  auto note = [&](const std::string& what, const std::string& name) {
    changes += (changes.empty() ? "" : "; ") + what + " " + name;
  };
  for (const auto& [name, bytes] : after) {
    auto it = before.find(name);
    if (it == before.end()) note("added", name);
    else if (it->second != bytes) note("changed", name);
  }
  for (const auto& [name, bytes] : before)
    if (!after.count(name)) note("removed", name);
  return changes;
}

void skip(const std::string& why) {
  std::printf("skipped: %s\n", why.c_str());
  std::fflush(stdout);
  std::_Exit(kSkipReturnCode);
}

}  // namespace animconv::test
