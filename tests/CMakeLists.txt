# Catch2 (v2, Debian's catch2) with one main for every test executable. tests/support/ holds
# what more than one folder of tests uses: running animconv, scratch folders, reading
# animation.glb, probing media, the bank scene directed once for a whole test run. A helper
# that one folder alone uses stays in that folder. A test that uses one of the others lists
# its source, ${ANIMCONV_TEST_SUPPORT}/NAME.cpp, so that its dependencies stay its own.
add_library(animconv_test_main STATIC support/catch_main.cpp support/test_support.cpp)
target_link_libraries(animconv_test_main PUBLIC Catch2::Catch2 animconv::core)
target_include_directories(animconv_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
animconv_test_code(animconv_test_main)
set(ANIMCONV_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)

# One folder of tests per stage; a stage's tests live in tests/<stage>/.
foreach(dir IN LISTS ANIMCONV_STAGES ITEMS cli models pipeline farm fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
