#include <catch2/catch.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/progress.h"
#include "test_support.h"

using namespace animconv;


TEST_CASE("a progress reporter prints its tenths and says when its loop is done") {
  const std::string out = test::stderrOf("core-progress", [] {
    ProgressReporter progress("count", 10);
    for (int i = 0; i < 10; ++i) progress.update();
    progress.done();
  });
  CHECK(out.find("count: 5/10 (50%)") != std::string::npos);
  CHECK(out.find("count: 10/10 done in ") != std::string::npos);
  CHECK(out.find("stopped") == std::string::npos);
}

TEST_CASE("a progress reporter left by an exception says how far it got and that it stopped, not done") {
  const std::string out = test::stderrOf("core-progress", [] {
    try {
      ProgressReporter progress("count", 10);
      for (int i = 0; i < 3; ++i) progress.update();
      throw std::runtime_error("no space left");
    } catch (const std::runtime_error&) {
    }
  });
  CHECK(out.find("count: 3/10 stopped after ") != std::string::npos);
  CHECK(out.find("done") == std::string::npos);
}

TEST_CASE("a progress reporter made while an exception unwinds, and ended with it, says done") {
  // The reporter counts only the exceptions thrown after it was made.
  struct Cleanup {
    ~Cleanup() {
      ProgressReporter progress("cleanup", 2);
      progress.update(2);
    }
  };
  const std::string out = test::stderrOf("core-progress", [] {
    try {
      Cleanup c;
      throw std::runtime_error("unwinding");
    } catch (const std::runtime_error&) {
    }
  });
  CHECK(out.find("cleanup: 2/2 done in ") != std::string::npos);
}

TEST_CASE("a quiet progress reporter prints nothing") {
  const std::string out = test::stderrOf("core-progress", [] {
    ProgressReporter progress("count", 4, true);
    progress.update(4);
  });
  CHECK(out.empty());
}
