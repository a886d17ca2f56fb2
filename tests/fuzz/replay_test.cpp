// Every input a fuzz target once failed on (tests/fuzz/corpus/<target>/), every repository
// file that seeds it (tests/fuzz/seeds.txt) and the stage files of a run of the bank scene are
// run through the targets again: each is accepted or rejected with a located input error,
// never a crash.
#include <catch2/catch.hpp>

#include <glob.h>

#include <fstream>
#include <sstream>

#include "fuzz_targets.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The repository files that seed `target`, by tests/fuzz/seeds.txt.
std::vector<fs::path> seedsOf(const std::string& target) {
  std::vector<fs::path> files;
  std::ifstream list("tests/fuzz/seeds.txt");
  std::string line;
  while (std::getline(list, line)) {
    std::istringstream words(line);
    std::string name, pattern;
    if (!(words >> name) || name[0] == '#' || name != target) continue;
    while (words >> pattern) {
      glob_t g{};
      if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
        for (size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
      ::globfree(&g);
    }
  }
  return files;
}

std::vector<fs::path> corpusOf(const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path("tests/fuzz/corpus") / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  return files;
}

}  // namespace

TEST_CASE("every fuzz target takes the inputs it once failed on and the repository's files") {
  size_t total = 0;
  for (const auto& target : animconv::fuzz::targets()) {
    std::vector<fs::path> inputs = corpusOf(target.name);
    for (const auto& s : seedsOf(target.name)) inputs.push_back(s);
    for (const auto& file : inputs) {
      INFO(target.name << ": " << file.string());
      const std::string bytes = bytesOf(file);
      target.run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());  // aborts on a finding
      ++total;
    }
  }
  CHECK(total >= 20);
  CHECK(!seedsOf("scene").empty());
}

TEST_CASE("the stage files of a run of the bank scene pass through their fuzz targets") {
  const fs::path dir = animconv::test::scratchDir("fuzz-stage-seeds");
  for (const char* stage : {"plan", "say", "speak", "behave", "animate"}) {
    const auto r = animconv::test::runCommand(animconv::test::animconvBinary() + " " + stage +
                                              " scenes/bank.json --quiet --out " + dir.string());
    INFO(stage << ": " << r.output);
    REQUIRE(r.exitCode == 0);
  }
  const std::pair<const char*, const char*> files[] = {{"dialogue", "dialogue.json"},   {"utterances", "utterances.json"},
                                                       {"speech", "speech.json"},       {"score", "score.json"},
                                                       {"animation-glb", "animation.glb"}};
  for (const auto& [target, file] : files) {
    INFO(target);
    const auto* t = animconv::fuzz::findTarget(target);
    REQUIRE(t);
    const std::string bytes = bytesOf(dir / file);
    REQUIRE(!bytes.empty());
    t->run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
}
