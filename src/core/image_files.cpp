#include "core/image_files.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace animconv::image_files {
namespace {

constexpr const char* kModule = "animconv-oiio.so";

// The program's own folder: the module is built beside animconv.
std::filesystem::path programFolder() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

const Functions* load() {
  std::string tried;
  std::vector<std::filesystem::path> folders{programFolder()};
  if (folders[0] != std::filesystem::path(ANIMCONV_MODULE_DIR)) folders.emplace_back(ANIMCONV_MODULE_DIR);
  for (const std::filesystem::path& dir : folders) {
    const std::filesystem::path path = dir / kModule;
    if (!std::filesystem::exists(path)) {
      tried += (tried.empty() ? "" : ", ") + path.string();
      continue;
    }
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept loaded to the end
    if (!module) throw Error(std::string("cannot load OpenImageIO's module: ") + dlerror());
    using Entry = const Functions* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(module, "animconv_oiio_functions"));
    if (!entry) throw Error(path.string() + ": not animconv's OpenImageIO module (no animconv_oiio_functions)");
    return entry();
  }
  throw Error("cannot find OpenImageIO's module " + std::string(kModule) + " (looked for " + tried +
              "); it is built beside animconv (scripts/build)");
}

}  // namespace

const Functions& oiio() {
  static std::once_flag once;
  static const Functions* functions = nullptr;
  std::call_once(once, [] { functions = load(); });
  return *functions;
}

}  // namespace animconv::image_files
