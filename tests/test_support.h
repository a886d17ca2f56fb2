#pragma once
// Shared by the tests: where the animconv binary is, a scratch folder per test, and a way
// to run the binary and capture what it prints.
#include <filesystem>
#include <string>

namespace animconv::test {

// $ANIMCONV_BIN, set by CTest (cmake/AnimconvHelpers.cmake).
std::string animconvBinary();

// A fresh, empty folder under $ANIMCONV_TEST_OUT (or build/test-out beside $ANIMCONV_BIN), unique to
// this process.
std::filesystem::path scratchDir(const std::string& name);

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};
CommandResult runCommand(const std::string& commandLine);

// The exit code CTest reads as "skipped" (SKIP_RETURN_CODE, cmake/AnimconvHelpers.cmake).
constexpr int kSkipReturnCode = 77;
// Reports the test case skipped and ends its process: for a case that needs an outside tool
// this machine lacks. CTest runs every case in a process of its own.
[[noreturn]] void skip(const std::string& why);

}  // namespace animconv::test
