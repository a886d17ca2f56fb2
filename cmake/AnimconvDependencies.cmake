# Every dependency is a Debian 12 package (scripts/packages.txt), found here; none is vendored.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(Catch2 2 REQUIRED)
include(Catch)
find_package(embree 3 REQUIRED)                 # target: embree
find_package(OpenImageIO REQUIRED)              # OpenImageIO::OpenImageIO
# Debian 12's OpenImageIO target names /usr/include/opencv4, which exists only with
# libopencv-dev (not needed here): drop it so CMake does not reject the target.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_dirs OpenImageIO::OpenImageIO ${_prop})
  if(_dirs)
    list(FILTER _dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_dirs}")
  endif()
endforeach()
find_package(OpenEXR REQUIRED)                  # OpenEXR::OpenEXR
find_package(TinyGLTF REQUIRED)                 # TinyGLTF::TinyGLTF
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libswresample libavutil)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PkgConfig::LIBDEFLATE: the PNGs (core/png_file.h)
find_package(Freetype REQUIRED)                 # Freetype::Freetype: the score picture's text
find_package(Fontconfig REQUIRED)               # Fontconfig::Fontconfig: its fonts' files

# Festival and the Edinburgh Speech Tools ship no CMake or pkg-config files.
find_path(FESTIVAL_INCLUDE_DIR festival.h PATH_SUFFIXES festival REQUIRED)
find_path(EST_INCLUDE_DIR EST.h PATH_SUFFIXES speech_tools REQUIRED)
find_library(FESTIVAL_LIBRARY Festival REQUIRED)
find_library(EST_TOOLS_LIBRARY estools REQUIRED)
find_library(EST_BASE_LIBRARY estbase REQUIRED)
find_library(EST_STRING_LIBRARY eststring REQUIRED)
add_library(animconv_festival INTERFACE)
add_library(Festival::Festival ALIAS animconv_festival)
target_include_directories(animconv_festival SYSTEM INTERFACE ${FESTIVAL_INCLUDE_DIR} ${EST_INCLUDE_DIR})
target_link_libraries(animconv_festival INTERFACE
  ${FESTIVAL_LIBRARY} ${EST_TOOLS_LIBRARY} ${EST_BASE_LIBRARY} ${EST_STRING_LIBRARY})
