// A run folder that another animconv is writing, that is read-only, or that runs out of
// space: the stage refuses or fails with one clear error and leaves the folder as it was
// (core/run_folder_lock.h, core/atomic_file.h). Render chunks share the folder.
#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <unistd.h>

#include <functional>

#include "bank_clip.h"
#include "core/error.h"
#include "core/run_folder_lock.h"

using namespace animconv;
namespace fs = std::filesystem;

namespace {

// Every stage's command on the run folder, at the prepared clip's size: render and mux on
// frames the folder lacks or has.
const std::vector<std::string> kStages = {
    "plan", "say", "speak", "behave", "animate",
    "render --frames 2:3 --resolution 64x36 --spp 1", "mux --frames 0:1", "run --frames 2:3 --resolution 64x36 --spp 1"};

// A run folder with every stage's output for frames 0:1 of the bank scene, at a small size.
fs::path preparedRun(const std::string& name) {
  const fs::path dir = test::scratchDir(name);
  const auto r = test::animconv(std::string("run ") + test::kBankScene + " --frames 0:1 --resolution 64x36 --spp 1 --quiet", dir);
  INFO(r.output);
  REQUIRE(r.exitCode == 0);
  return dir;
}

test::CommandResult stage(const std::string& command, const fs::path& out, const std::string& shellPrefix = "") {
  const std::string verb = command.substr(0, command.find(' '));
  const std::string rest = command.size() > verb.size() ? command.substr(verb.size()) : "";
  return test::runCommand("bash -c " + test::shellQuoted(shellPrefix + "exec " + test::animconvBinary() + " " + verb +
                                                         " " + test::kBankScene + rest + " --quiet --out '" +
                                                         out.string() + "'"));
}

size_t lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Every stage's command (kStages) on the run folder, after `shellPrefix`: each fails (exit 1)
// with the one error `checkError` looks for, and leaves the folder as it was.
void everyStageFails(const fs::path& dir, const std::function<void(const std::string& output)>& checkError,
                     const std::string& shellPrefix = "") {
  const auto before = test::folderContents(dir);
  for (const auto& command : kStages) {
    INFO(command);
    const auto r = stage(command, dir, shellPrefix);
    INFO(r.output);
    CHECK(r.exitCode == kExitFailure);
    checkError(r.output);
    CHECK(test::folderChanges(before, test::folderContents(dir)) == "");
  }
}

// A mount made for one test and always undone.
struct TestMount {
  fs::path target;
  bool mounted = false;
  ~TestMount() {
    if (mounted) ::umount2(target.c_str(), MNT_DETACH);
  }
};

}  // namespace

TEST_CASE("a stage refuses a run folder that another animconv writes, and leaves it as it was") {
  const fs::path dir = preparedRun("pipeline-run-folder-busy");
  const RunFolderLock held(dir, RunFolderLock::Mode::Exclusive, "animconv run");
  everyStageFails(dir, [&](const std::string& output) {
    CHECK(output.find(dir.string() + " is in use: animconv run (pid " + std::to_string(::getpid()) + " on ") !=
          std::string::npos);
    CHECK(output.find("give this command another --out") != std::string::npos);
    CHECK(lines(output) == 1);
  });
}

TEST_CASE("render chunks share a run folder, and no other stage starts while one renders") {
  const fs::path dir = preparedRun("pipeline-run-folder-chunks");
  {
    // As a farm's chunk would while it renders.
    const RunFolderLock chunk(dir, RunFolderLock::Mode::Shared, "animconv render");
    const auto before = test::folderContents(dir);
    for (const char* command : {"behave", "mux --frames 0:1"}) {
      const auto r = stage(command, dir);
      INFO(command << ": " << r.output);
      CHECK(r.exitCode == kExitFailure);
      CHECK(r.output.find("is in use: one or more 'animconv render' processes is writing it") != std::string::npos);
      CHECK(test::folderChanges(before, test::folderContents(dir)) == "");
    }
    const auto r = stage("render --frames 2:3 --resolution 64x36 --spp 1", dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "frames" / "00003.png"));
  }
  // Two chunks started together both finish; the mux then finds every frame of 0:7.
  const std::string render = test::animconvBinary() + " render " + test::kBankScene +
                             " --resolution 64x36 --spp 1 --quiet --out '" + dir.string() + "' --frames ";
  const auto both = test::runCommand("bash -c " + test::shellQuoted(render + "4:5 & a=$!; " + render +
                                                                    "6:7 & b=$!; wait $a && wait $b"));
  INFO(both.output);
  CHECK(both.exitCode == 0);
  const auto mux = stage("mux --frames 0:7", dir);
  INFO(mux.output);
  CHECK(mux.exitCode == 0);
}

TEST_CASE("a read-only run folder: one clear error, and the folder as it was") {
  const fs::path dir = preparedRun("pipeline-run-folder-read-only");
  TestMount mount{dir};
  std::string reason = "Permission denied";
  if (::geteuid() == 0) {
    // root writes through permissions: make the folder read-only for real, as a mount.
    if (::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) != 0)
      test::skip("this machine does not let root bind-mount a folder read-only");
    mount.mounted = true;
    if (::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
      test::skip("this machine does not let root remount a folder read-only");
    reason = "Read-only file system";
  } else {
    fs::permissions(dir, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                    fs::perm_options::remove);
  }
  everyStageFails(dir, [&](const std::string& output) {
    CHECK(output == "animconv: cannot write into the run folder " + dir.string() + ": " + reason + "\n");
  });
  if (::geteuid() != 0) fs::permissions(dir, fs::perms::owner_write, fs::perm_options::add);
}

TEST_CASE("past a file size limit, each stage reports one clear error and leaves the folder as it was") {
  const fs::path dir = preparedRun("pipeline-run-folder-size-limit");
  fs::remove(dir / "frames" / "00002.png");
  fs::remove(dir / "frames" / "00003.png");
  // 1 KiB: more than the lock file's line, less than any stage's outputs.
  everyStageFails(
      dir,
      [&](const std::string& output) {
        CHECK(output.rfind("animconv: cannot write " + dir.string() + "/", 0) == 0);
        CHECK(output.find(": File too large\n") != std::string::npos);
        CHECK(lines(output) == 1);
      },
      "ulimit -f 1; ");
  const auto before = test::folderContents(dir);
  // Limits that let a stage write its first outputs and not its largest: none of them appears.
  for (const auto& [command, kib] : std::vector<std::pair<std::string, int>>{
           {"speak", 100}, {"behave", 4}, {"mux --frames 0:1", 16}}) {
    INFO(command << " with " << kib << " KiB");
    const auto r = stage(command, dir, "ulimit -f " + std::to_string(kib) + "; ");
    INFO(r.output);
    CHECK(r.exitCode == kExitFailure);
    CHECK(r.output.find(": File too large\n") != std::string::npos);
    CHECK(test::folderChanges(before, test::folderContents(dir)) == "");
  }
}

TEST_CASE("a full disk: speak reports it and leaves the folder as it was") {
  if (::geteuid() != 0) test::skip("mounting a small tmpfs needs root");
  const fs::path from = preparedRun("pipeline-run-folder-full-source");
  const fs::path dir = test::scratchDir("pipeline-run-folder-full");
  TestMount mount{dir};
  // Room for speak's input, not for its WAVs.
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=128k") != 0)
    test::skip("this machine does not let root mount a tmpfs");
  mount.mounted = true;
  for (const char* file : {"dialogue.json", "utterances.json", ".animconv.lock"}) fs::copy_file(from / file, dir / file);
  const auto before = test::folderContents(dir);
  const auto r = stage("speak", dir);
  INFO(r.output);
  CHECK(r.exitCode == kExitFailure);
  CHECK(r.output.rfind("animconv: cannot write " + dir.string() + "/", 0) == 0);
  CHECK(r.output.find(": No space left on device\n") != std::string::npos);
  CHECK(lines(r.output) == 1);
  CHECK(test::folderChanges(before, test::folderContents(dir)) == "");
}
