#pragma once
// One error type for the whole program. A located error prints as
//   scenes/bank.json:12:7: agents[1].voice: expected a string
// (file:line:column as pbrt's FileLoc, then the JSON path, then what was expected).
#include <stdexcept>
#include <string>

namespace animconv {

struct FileLoc {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string toString() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(std::string message);
  Error(FileLoc loc, std::string jsonPath, std::string message);

  const FileLoc& loc() const { return loc_; }
  const std::string& jsonPath() const { return jsonPath_; }
  const std::string& message() const { return message_; }
  // Bad input (a malformed scene, an unknown voice, a missing input file) exits 2;
  // a failure while running a stage exits 1. Located errors are always bad input.
  bool isInputError() const { return inputError_; }

 protected:
  bool inputError_ = false;

 private:
  FileLoc loc_;
  std::string jsonPath_;
  std::string message_;
};

// An error in what the user gave: a value with no location in a file (an unknown voice
// named on the command line, a stage's input file that is missing).
class InputError : public Error {
 public:
  explicit InputError(std::string message) : Error(std::move(message)) { inputError_ = true; }
};

// Exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,    // a stage failed while running
  kExitBadInput = 2,   // the scene or an input file is malformed
};

}  // namespace animconv
