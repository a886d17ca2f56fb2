animconv_library(core
  SOURCES error.cpp rng.cpp progress.cpp atomic_file.cpp run_folder_lock.cpp json_document.cpp json_strict.cpp json_io.cpp model_files.cpp command_line.cpp image_files.cpp png_file.cpp
  DEPS nlohmann_json::nlohmann_json fmt::fmt Threads::Threads PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})

# OpenImageIO's calls, in a module the program loads when it first needs one
# (core/image_files.h), built beside animconv; the test programs find it in the build folder.
add_library(animconv-oiio MODULE oiio_module.cpp)
set_target_properties(animconv-oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(animconv-oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(animconv-oiio PRIVATE OpenImageIO::OpenImageIO)
animconv_warnings(animconv-oiio)
add_dependencies(animconv_core animconv-oiio)
set_source_files_properties(image_files.cpp PROPERTIES COMPILE_DEFINITIONS ANIMCONV_MODULE_DIR="${PROJECT_BINARY_DIR}")
