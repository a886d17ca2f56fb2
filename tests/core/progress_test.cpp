#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"
#include "core/progress.h"
#include "test_support.h"

using namespace animconv;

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

// What the reporters made inside `body` print to stderr (a file, not a terminal: plain lines).
template <typename Body>
std::string stderrOf(Body body) {
  const std::filesystem::path path = test::scratchDir("core-progress") / "stderr.txt";
  {
    StderrToFile redirect(path);
    body();
  }
  return readFile(path);
}

}  // namespace

TEST_CASE("a progress reporter prints its tenths and says when its loop is done") {
  const std::string out = stderrOf([] {
    ProgressReporter progress("count", 10);
    for (int i = 0; i < 10; ++i) progress.update();
    progress.done();
  });
  CHECK(out.find("count: 5/10 (50%)") != std::string::npos);
  CHECK(out.find("count: 10/10 done in ") != std::string::npos);
  CHECK(out.find("stopped") == std::string::npos);
}

TEST_CASE("a progress reporter left by an exception says how far it got and that it stopped, not done") {
  const std::string out = stderrOf([] {
    try {
      ProgressReporter progress("count", 10);
      for (int i = 0; i < 3; ++i) progress.update();
      throw std::runtime_error("no space left");
    } catch (const std::runtime_error&) {
    }
  });
  CHECK(out.find("count: 3/10 stopped after ") != std::string::npos);
  CHECK(out.find("done") == std::string::npos);
}

TEST_CASE("a progress reporter made while an exception unwinds, and ended with it, says done") {
  // The reporter counts only the exceptions thrown after it was made.
  struct Cleanup {
    ~Cleanup() {
      ProgressReporter progress("cleanup", 2);
      progress.update(2);
    }
  };
  const std::string out = stderrOf([] {
    try {
      Cleanup c;
      throw std::runtime_error("unwinding");
    } catch (const std::runtime_error&) {
    }
  });
  CHECK(out.find("cleanup: 2/2 done in ") != std::string::npos);
}

TEST_CASE("a quiet progress reporter prints nothing") {
  const std::string out = stderrOf([] {
    ProgressReporter progress("count", 4, true);
    progress.update(4);
  });
  CHECK(out.empty());
}
