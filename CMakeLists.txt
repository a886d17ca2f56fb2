cmake_minimum_required(VERSION 3.25)
project(animconv VERSION 0.1.0 LANGUAGES C CXX)

# Release unless asked otherwise: renders are the slow part and tests render too.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AnimconvDependencies)
include(AnimconvHelpers)
include(AnimconvSanitizers)

# One library per pipeline stage, in pipeline order (README.md). A stage links only
# core and the contracts of the stages before it.
set(ANIMCONV_STAGES core scene dialogue language speech patnet behavior figure motion direction render video export
    CACHE STRING "The stage libraries to build, in pipeline order (a developer may build a prefix)")
# A build folder configured before the direction and export stages existed keeps the old list
# in its cache: the full pipeline of then is the full pipeline of now.
if("video" IN_LIST ANIMCONV_STAGES AND NOT "direction" IN_LIST ANIMCONV_STAGES)
  list(FIND ANIMCONV_STAGES render _render_at)
  list(INSERT ANIMCONV_STAGES ${_render_at} direction)
  set(ANIMCONV_STAGES "${ANIMCONV_STAGES}" CACHE STRING "The stage libraries to build, in pipeline order" FORCE)
endif()
if("video" IN_LIST ANIMCONV_STAGES AND NOT "export" IN_LIST ANIMCONV_STAGES)
  list(APPEND ANIMCONV_STAGES export)
  set(ANIMCONV_STAGES "${ANIMCONV_STAGES}" CACHE STRING "The stage libraries to build, in pipeline order" FORCE)
endif()
foreach(stage IN LISTS ANIMCONV_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/CMakeLists.txt)
    add_subdirectory(src/${stage})
  endif()
endforeach()
# The render farm sits beside the CLI, after every stage (it submits the render and the mux).
if(TARGET animconv_render)
  add_subdirectory(src/farm)
endif()
add_subdirectory(src/cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
