#pragma once
// The fuzz targets: each feeds one reader of outside input (the scene loader, a stage's
// contract, a glTF binary, a models/ file) with arbitrary bytes. A reader may accept the
// bytes or reject them with animconv's located input error; anything else (a crash, a
// sanitizer report, a leak, another exception, an error that is not bad input) is a finding.
//
// The corpus replay test (replay_test.cpp) runs every target on the inputs of
// tests/fuzz/corpus/<target>/, the repository's files named in seeds.txt and a run's stage
// files.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace animconv::fuzz {

struct Target {
  const char* name;                                 // "scene": tests/fuzz/corpus/scene/
  void (*run)(const uint8_t* data, size_t size);    // aborts on a finding
};

const std::vector<Target>& targets();
const Target* findTarget(const std::string& name);

}  // namespace animconv::fuzz
