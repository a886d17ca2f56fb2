# The whole scene in glTF (animconv export) on the bank scene directed through the real stages.
animconv_test(export
  SOURCES export_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../direction/bank_run.cpp
  DEPS animconv::export TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
target_include_directories(test_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../direction)
