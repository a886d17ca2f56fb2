#include "patnet/trace.h"

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace animconv::patnet {

std::string formatTrace(const std::vector<Transition>& trace) {
  std::string out = "time\tnet\tfrom\tto\twhy\n";
  for (const auto& t : trace)
    out += fmt::format("{:.4f}\t{}#{}\t{}\t{}\t{}\n", t.time, t.net, t.netId, t.from.empty() ? "-" : t.from,
                       t.to, t.why);
  return out;
}

void writeTrace(const std::filesystem::path& path, const std::vector<Transition>& trace) {
  writeFileAtomic(path, formatTrace(trace));
}

}  // namespace animconv::patnet
