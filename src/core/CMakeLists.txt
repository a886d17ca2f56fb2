animconv_library(core
  SOURCES error.cpp rng.cpp progress.cpp atomic_file.cpp run_folder_lock.cpp json_document.cpp json_strict.cpp json_io.cpp model_files.cpp command_line.cpp
  DEPS nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
