#pragma once
// Shared by the tests: where the animconv binary is, a scratch folder per test, and a way
// to run the binary and capture what it prints.
#include <filesystem>
#include <functional>
#include <map>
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

// Every file under `dir` (hidden ones too), by path relative to it, with its bytes: two
// snapshots compare equal when a command left the folder as it was.
std::map<std::string, std::string> folderContents(const std::filesystem::path& dir);
using FolderContents = std::map<std::string, std::string>;
// What differs between two snapshots ("added x; changed y; removed z"), empty when nothing.
std::string folderChanges(const FolderContents& before, const FolderContents& after);

// What the process printed to stderr while `body` ran (into a file in scratchDir(name), so
// not a terminal: progress reporters print plain lines). Stderr is restored even if `body`
// throws, and the exception goes on.
std::string stderrOf(const std::string& name, const std::function<void()>& body);

// The exit code CTest reads as "skipped" (SKIP_RETURN_CODE, cmake/AnimconvHelpers.cmake).
constexpr int kSkipReturnCode = 77;
// Reports the test case skipped and ends its process: for a case that needs an outside tool
// this machine lacks. CTest runs every case in a process of its own.
[[noreturn]] void skip(const std::string& why);

}  // namespace animconv::test
