#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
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

void skip(const std::string& why) {
  std::printf("skipped: %s\n", why.c_str());
  std::fflush(stdout);
  std::_Exit(kSkipReturnCode);
}

}  // namespace animconv::test
