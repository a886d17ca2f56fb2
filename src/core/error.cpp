#include "core/error.h"

namespace animconv {

std::string FileLoc::toString() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

static std::string compose(const FileLoc& loc, const std::string& path, const std::string& msg) {
  std::string s;
  if (!loc.file.empty()) s += loc.toString() + ": ";
  if (!path.empty()) s += path + ": ";
  return s + msg;
}

Error::Error(std::string message) : std::runtime_error(message), message_(std::move(message)) {}

Error::Error(FileLoc loc, std::string jsonPath, std::string message)
    : std::runtime_error(compose(loc, jsonPath, message)),
      loc_(std::move(loc)),
      jsonPath_(std::move(jsonPath)),
      message_(std::move(message)) {
  inputError_ = true;
}

}  // namespace animconv
