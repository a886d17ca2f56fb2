# The fuzz targets (fuzz_targets.h): always built into the replay test, which runs every input
# of tests/fuzz/corpus/ and the repository's seed files through them; with ANIMCONV_FUZZ (clang,
# scripts/fuzz) also one libFuzzer program per target, fuzz-<target>.
add_library(animconv_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(animconv_fuzz_targets PUBLIC animconv::core animconv::scene animconv::dialogue
  animconv::language animconv::speech animconv::behavior animconv::figure animconv::motion animconv::render)
animconv_warnings(animconv_fuzz_targets)

animconv_test(fuzz SOURCES replay_test.cpp DEPS animconv_fuzz_targets)

if(ANIMCONV_FUZZ)
  foreach(target scene dialogue utterances speech score animation-glb figure-glb gestures handshapes
                 motion-limits visemes gaze-defaults figures voices)
    add_executable(fuzz-${target} fuzz_main.cpp)
    target_compile_definitions(fuzz-${target} PRIVATE ANIMCONV_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz-${target} PRIVATE animconv_fuzz_targets)
    target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
