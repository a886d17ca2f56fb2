# Catch2 (v2, Debian's catch2) with one main for every test executable.
add_library(animconv_test_main STATIC catch_main.cpp test_support.cpp)
target_link_libraries(animconv_test_main PUBLIC Catch2::Catch2 animconv::core)
target_include_directories(animconv_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# One folder of tests per stage; a stage's tests live in tests/<stage>/.
foreach(dir IN LISTS ANIMCONV_STAGES ITEMS face cli pipeline farm fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
