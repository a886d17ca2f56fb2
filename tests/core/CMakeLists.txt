animconv_test(core
  SOURCES rng_test.cpp json_document_test.cpp json_fields_test.cpp atomic_file_test.cpp time_test.cpp model_files_test.cpp progress_test.cpp
  DEPS animconv::core)
