#include "farm/slurm.h"

#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

#include <fmt/core.h>

#include "core/error.h"
#include "farm/process.h"

namespace animconv::farm {

namespace {

std::string commaList(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

// Runs a Slurm client command; throws Error when it is missing or does not answer in time.
ProcessResult slurmCommand(const std::vector<std::string>& argv) {
  ProcessResult r = runProcess(argv, Slurm::kAnswerLimit);
  if (r.notFound)
    throw Error(fmt::format("{} not found: animconv farm needs Slurm's client commands on PATH (Debian: slurm-client; "
                            "scripts/slurm-local runs a one-node cluster)",
                            argv[0]));
  if (r.timedOut)
    throw Error(fmt::format("{} did not answer within {} s: is the Slurm controller up (SLURM_CONF={})?", argv[0],
                            Slurm::kAnswerLimit.count(), std::getenv("SLURM_CONF") ? std::getenv("SLURM_CONF") : "unset"));
  return r;
}

}  // namespace

void Slurm::probe(const std::vector<std::string>& sbatchOptions) const {
  std::vector<std::string> argv{"sbatch", "--test-only"};
  argv.insert(argv.end(), sbatchOptions.begin(), sbatchOptions.end());
  argv.push_back("--wrap=true");
  const ProcessResult r = slurmCommand(argv);
  if (r.exitCode != 0) throw Error("Slurm refuses the jobs' options: " + r.message());
}

std::string Slurm::submit(const std::vector<std::string>& args) const {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = slurmCommand(argv);
  if (r.exitCode != 0) throw Error("sbatch failed: " + r.message());
  // --parsable prints "<id>" or "<id>;<cluster>".
  std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch printed no job id: " + r.message());
  return id;
}

void Slurm::cancel(const std::vector<std::string>& jobIds) const {
  if (jobIds.empty()) return;
  std::vector<std::string> argv{"scancel", "--quiet"};
  argv.insert(argv.end(), jobIds.begin(), jobIds.end());
  slurmCommand(argv);
}

bool Slurm::requeuesExit(int code) const {
  const ProcessResult r = slurmCommand({"scontrol", "show", "config"});
  if (r.exitCode != 0) throw Error("scontrol show config failed: " + r.message());
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("RequeueExit ", 0) != 0) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return false;
    std::string value = line.substr(eq + 1);
    value.erase(0, value.find_first_not_of(' '));
    return exitCodeListed(value, code);
  }
  return false;
}

std::optional<int> Slurm::respondingNodes(const std::string& partition) const {
  std::vector<std::string> argv{"sinfo", "--noheader", "--Node", "--responding", "--format=%N"};
  if (!partition.empty()) argv.push_back("--partition=" + partition);
  ProcessResult r;
  try {
    r = slurmCommand(argv);
  } catch (const Error&) {
    return std::nullopt;
  }
  if (r.exitCode != 0) return std::nullopt;
  // A node in several partitions is listed once for each.
  std::set<std::string> nodes;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) nodes.insert(line);
  return static_cast<int>(nodes.size());
}

std::optional<QueueView> Slurm::queue(const std::vector<std::string>& jobIds) const {
  if (jobIds.empty()) return QueueView{};
  ProcessResult r;
  try {
    r = slurmCommand({"squeue", "--noheader", "--array", "--states=all", "--jobs=" + commaList(jobIds),
                      "--format=%i|%T|%r|%o"});
  } catch (const Error&) {
    return std::nullopt;
  }
  QueueView view;
  // Only unknown ids: squeue says "Invalid job id specified" and exits 1.
  if (r.exitCode != 0) {
    if (r.err.find("Invalid job id") != std::string::npos) return view;
    return std::nullopt;
  }
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const size_t a = line.find('|'), b = line.find('|', a + 1), c = line.find('|', b + 1);
    if (a == std::string::npos || b == std::string::npos || c == std::string::npos) continue;
    view[line.substr(0, a)] = {line.substr(a + 1, b - a - 1), line.substr(b + 1, c - b - 1), line.substr(c + 1)};
  }
  return view;
}

bool exitCodeListed(const std::string& list, int code) {
  std::istringstream parts(list);
  for (std::string part; std::getline(parts, part, ',');) {
    int lo = 0, hi = 0;
    const size_t dash = part.find('-');
    const char* end = part.data() + part.size();
    if (dash == std::string::npos) {
      if (std::from_chars(part.data(), end, lo).ec != std::errc()) continue;
      hi = lo;
    } else if (std::from_chars(part.data(), part.data() + dash, lo).ec != std::errc() ||
               std::from_chars(part.data() + dash + 1, end, hi).ec != std::errc()) {
      continue;
    }
    if (code >= lo && code <= hi) return true;
  }
  return false;
}

}  // namespace animconv::farm
