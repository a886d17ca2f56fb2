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
  const char* base = std::getenv("ANIMCONV_TEST_OUT");
  // CTest runs every test case as its own process, several at once: the process id keeps
  // two cases that share a name from clearing each other's folder.
  std::filesystem::path dir = std::filesystem::path(base ? base : std::filesystem::temp_directory_path().string()) /
                              (name + "." + std::to_string(::getpid()));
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

}  // namespace animconv::test
