#include "core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <exception>

namespace animconv {

static bool gQuietByDefault = false;
void ProgressReporter::setQuietByDefault(bool quiet) { gQuietByDefault = quiet; }

ProgressReporter::ProgressReporter(std::string title, int64_t total, bool quiet)
    : title_(std::move(title)),
      total_(total > 0 ? total : 1),
      quiet_(quiet || gQuietByDefault),
      terminal_(isatty(STDERR_FILENO) != 0),
      uncaught_(std::uncaught_exceptions()),
      start_(std::chrono::steady_clock::now()),
      lastPrint_(start_) {}

ProgressReporter::~ProgressReporter() {
  finish(std::uncaught_exceptions() > uncaught_ ? Line::Stopped : Line::Done);
}

double ProgressReporter::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::update(int64_t n) {
  const int64_t now = done_.fetch_add(n) + n;
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  print(now, Line::Running);
}

void ProgressReporter::done() { finish(Line::Done); }

void ProgressReporter::finish(Line how) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!quiet_) print(done_.load(), how);
}

void ProgressReporter::print(int64_t count, Line line) {
  const bool final = line != Line::Running;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(count) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - count) / rate : 0.0;
  if (terminal_) {
    if (!final && std::chrono::duration<double>(now - lastPrint_).count() < 0.1) return;
    lastPrint_ = now;
    const int width = 30;
    const int filled = static_cast<int>(width * count / total_);
    std::string bar(static_cast<size_t>(filled), '=');
    bar.resize(width, ' ');
    const char* word = line == Line::Done ? "took" : line == Line::Stopped ? "stopped after" : "left";
    std::fprintf(stderr, "\r%s [%s] %lld/%lld  %.1f/s  %s %.0fs", title_.c_str(), bar.c_str(),
                 static_cast<long long>(count), static_cast<long long>(total_), rate, word, final ? elapsed : left);
    if (final) std::fputc('\n', stderr);
    std::fflush(stderr);
    return;
  }
  const int decile = static_cast<int>(10 * count / total_);
  if (!final && decile == lastDecile_) return;
  lastDecile_ = decile;
  if (final)
    std::fprintf(stderr, "%s: %lld/%lld %s %.1fs\n", title_.c_str(), static_cast<long long>(count),
                 static_cast<long long>(total_), line == Line::Done ? "done in" : "stopped after", elapsed);
  else
    std::fprintf(stderr, "%s: %lld/%lld (%d%%), %.1f/s, %.0fs left\n", title_.c_str(),
                 static_cast<long long>(count), static_cast<long long>(total_), decile * 10, rate,
                 left);
}

}  // namespace animconv
