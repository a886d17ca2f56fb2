#include "cli/child_stage.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "core/error.h"
#include "core/run_folder_lock.h"

extern char** environ;

namespace animconv::cli {

namespace {

int waitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error(std::string("waiting for the child stage: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

ChildStage::ChildStage(const std::vector<std::string>& args, int lockFd) {
  // A child that stops early must not kill the run with SIGPIPE: the write fails instead.
  ::signal(SIGPIPE, SIG_IGN);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> all{self};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).rfind(std::string(RunFolderLock::kInheritedFdVariable) + "=", 0) != 0) env.push_back(*e);
  if (lockFd >= 0) env.push_back(std::string(RunFolderLock::kInheritedFdVariable) + "=" + std::to_string(lockFd));
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("cannot make a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);  // dup2 clears close-on-exec
  const int e = posix_spawn(&pid_, self.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (lockFd >= 0) ::close(lockFd);
  if (e != 0) {
    ::close(fds[1]);
    throw Error("cannot start " + self + ": " + std::strerror(e));
  }
  input_ = fds[1];
}

ChildStage::~ChildStage() {
  if (pid_ < 0) return;
  if (input_ >= 0) ::close(input_);
  ::kill(pid_, SIGTERM);
  try {
    waitFor(pid_);
  } catch (...) {
  }
}

int ChildStage::finish() {
  if (input_ >= 0) ::close(input_), input_ = -1;
  const int code = waitFor(pid_);
  pid_ = -1;
  return code;
}

}  // namespace animconv::cli
