// One libFuzzer program per target: built with -DANIMCONV_FUZZ_TARGET="scene" and
// -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt, ANIMCONV_FUZZ).
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const animconv::fuzz::Target* target = [] {
    const animconv::fuzz::Target* t = animconv::fuzz::findTarget(ANIMCONV_FUZZ_TARGET);
    if (!t) {
      std::fprintf(stderr, "no fuzz target '%s'\n", ANIMCONV_FUZZ_TARGET);
      std::abort();
    }
    return t;
  }();
  target->run(data, size);
  return 0;
}
