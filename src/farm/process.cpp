#include "farm/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "core/error.h"

extern char** environ;

namespace animconv::farm {

namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

// A pipe whose read end stays here (non-blocking) and whose write end the child gets.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (::pipe2(fd, O_CLOEXEC) != 0) throw Error(std::string("cannot make a pipe: ") + std::strerror(errno));
    ::fcntl(fd[0], F_SETFL, O_NONBLOCK);
  }
  ~Pipe() {
    for (int f : fd)
      if (f >= 0) ::close(f);
  }
  void closeWrite() { ::close(fd[1]), fd[1] = -1; }
};

// Reads what is there; false at end of file.
bool drain(int fd, std::string& into) {
  std::array<char, 4096> buf;
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n > 0) into.append(buf.data(), static_cast<size_t>(n));
    else if (n == 0) return false;
    else return errno == EAGAIN || errno == EINTR;
  }
}

}  // namespace

std::string ProcessResult::message() const {
  std::string m = trimmed(err);
  return m.empty() ? trimmed(out) : m;
}

ProcessResult runProcess(const std::vector<std::string>& argv, std::chrono::milliseconds limit) {
  ProcessResult result;
  std::vector<std::string> words = argv;
  std::vector<char*> cargv;
  for (auto& w : words) cargv.push_back(w.data());
  cargv.push_back(nullptr);
  Pipe out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err.fd[1], 2);
  pid_t pid = -1;
  const int e = posix_spawnp(&pid, cargv[0], &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  out.closeWrite(), err.closeWrite();
  if (e != 0) {
    result.notFound = true;
    result.err = argv[0] + ": " + std::strerror(e);
    return result;
  }
  const auto deadline = std::chrono::steady_clock::now() + limit;
  bool outOpen = true, errOpen = true;
  while (outOpen || errOpen) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      result.timedOut = true;
      ::kill(pid, SIGKILL);
      break;
    }
    std::array<pollfd, 2> fds{pollfd{outOpen ? out.fd[0] : -1, POLLIN, 0}, pollfd{errOpen ? err.fd[0] : -1, POLLIN, 0}};
    if (::poll(fds.data(), fds.size(), static_cast<int>(left.count())) < 0 && errno != EINTR) break;
    if (outOpen && fds[0].revents) outOpen = drain(out.fd[0], result.out);
    if (errOpen && fds[1].revents) errOpen = drain(err.fd[0], result.err);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) result.exitCode = 128 + WTERMSIG(status);
  // posix_spawnp reports a program it could not run as exit status 127 of the child.
  if (result.exitCode == 127 && result.out.empty() && result.err.empty()) {
    result.notFound = true;
    result.err = argv[0] + ": not found on PATH";
  }
  return result;
}

std::string shellQuote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./:=,%@+") ==
                           std::string::npos)
    return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string shellWords(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& w : argv) s += (s.empty() ? "" : " ") + shellQuote(w);
  return s;
}

}  // namespace animconv::farm
