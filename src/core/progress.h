#pragma once
// A progress reporter for long loops, after pbrt's ProgressReporter: a bar with rate and
// time left on a terminal, plain lines (every 10 %) otherwise, nothing when quiet.
// update() may be called from several threads. A reporter left by an exception says how far
// its loop got and that it stopped, never that it is done.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace animconv {

class ProgressReporter {
 public:
  ProgressReporter(std::string title, int64_t total, bool quiet = false);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  void update(int64_t n = 1);
  void done();
  double elapsedSeconds() const;

  static void setQuietByDefault(bool quiet);  // --quiet on the command line

 private:
  enum class Line { Running, Done, Stopped };
  void finish(Line how);
  void print(int64_t doneCount, Line line);

  std::string title_;
  int64_t total_;
  bool quiet_;
  bool terminal_;
  bool finished_ = false;
  int uncaught_;  // std::uncaught_exceptions() when made: more when the destructor runs means unwinding
  std::atomic<int64_t> done_{0};
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastPrint_;
  std::mutex mutex_;
};

}  // namespace animconv
