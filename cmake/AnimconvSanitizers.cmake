# Builds instrumented for finding memory and undefined-behaviour errors. Both options apply to
# every target of the project (the Debian libraries it links are not instrumented).
#
# ANIMCONV_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer, and
#   no recovery: the first report ends the process with an error, so a test that triggers one
#   fails. `scripts/test --sanitize` configures build-sanitize/ with it.
# ANIMCONV_FUZZ: the same sanitizers plus libFuzzer's coverage instrumentation, for the fuzz
#   targets in tests/fuzz/ (clang only; `scripts/fuzz` configures build-fuzz/ with it).
option(ANIMCONV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANIMCONV_FUZZ "Build the libFuzzer targets (clang), instrumented as ANIMCONV_SANITIZE" OFF)

if(ANIMCONV_SANITIZE OR ANIMCONV_FUZZ)
  set(_sanitizers address,undefined)
  add_compile_options(-fsanitize=${_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_sanitizers} -fno-sanitize-recover=all)
  # Line tables are enough for the reports' stack traces and compile faster than full -g;
  # assertions stay on (nlohmann-json's and glm's catch misuse the sanitizers cannot see).
  add_compile_options(-g1 -UNDEBUG)
endif()

if(ANIMCONV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ANIMCONV_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage for the fuzzer in every library; the fuzz targets themselves link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# animconv_test_code(TARGET): a test program's own code compiles at -O0 in a sanitized build.
# The tests spend their time in the stages' libraries and in animconv, which keep -O2; the
# test files are mostly Catch2 assertions, which take minutes per file to optimise under the
# sanitizers and gain nothing from it.
function(animconv_test_code target)
  if(ANIMCONV_SANITIZE)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()
