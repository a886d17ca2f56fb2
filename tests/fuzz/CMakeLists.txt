# The fuzz targets (fuzz_targets.h), built into the replay test, which runs every input of
# tests/fuzz/corpus/, the repository's seed files and a run's stage files through them.
add_library(animconv_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(animconv_fuzz_targets PUBLIC animconv::core animconv::scene animconv::dialogue
  animconv::language animconv::speech animconv::behavior animconv::figure animconv::motion animconv::render)
animconv_warnings(animconv_fuzz_targets)

animconv_test(fuzz SOURCES replay_test.cpp DEPS animconv_fuzz_targets)

