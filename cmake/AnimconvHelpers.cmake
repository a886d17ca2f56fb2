# animconv_library(NAME SOURCES ... DEPS ...): one stage library, animconv::NAME.
function(animconv_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(animconv_${name} STATIC ${ARG_SOURCES})
  add_library(animconv::${name} ALIAS animconv_${name})
  target_include_directories(animconv_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(animconv_${name} PUBLIC ${ARG_DEPS})
  animconv_warnings(animconv_${name})
endfunction()

function(animconv_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter
    # GCC 12 reports std::string concatenations at -O3 as overlapping memcpy (a known false positive).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# animconv_test(NAME SOURCES ... DEPS ... [LABEL label] [PROPERTIES ...]): a Catch2
# executable whose test cases are registered one by one with CTest, labelled NAME (or
# LABEL), each with the extra test PROPERTIES given (e.g. FIXTURES_REQUIRED). Tests run from
# the source tree's root so that scenes/, models/ and golden/ resolve as they do for a user.
function(animconv_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL ${name})
  endif()
  # A ';' in a test case's name splits it in CTest, whose filter then matches no case and
  # passes without running anything: such names are refused here.
  foreach(source ${ARG_SOURCES})
    get_filename_component(path ${source} ABSOLUTE)
    file(READ ${path} content)
    if(content MATCHES "TEST_CASE\\(\"[^\"]*;")
      message(FATAL_ERROR "${path}: a TEST_CASE name holds ';', which CTest splits into a name that runs nothing; use ',' or ':'")
    endif()
  endforeach()
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE animconv_test_main ${ARG_DEPS})
  animconv_warnings(test_${name})
  animconv_test_code(test_${name})
  catch_discover_tests(test_${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    TEST_PREFIX "${name}."
    # One value per property: PROPERTIES splits on ';'.
    PROPERTIES LABELS ${ARG_LABEL}
               SKIP_RETURN_CODE 77  # test::skip(), tests/support/test_support.h
               ENVIRONMENT "ANIMCONV_BIN=$<TARGET_FILE:animconv>"
               ${ARG_PROPERTIES})

endfunction()
