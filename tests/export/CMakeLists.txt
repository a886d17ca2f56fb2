# The whole scene in glTF (animconv export) on the bank scene directed through the real stages.
animconv_test(export
  SOURCES export_test.cpp ${ANIMCONV_TEST_SUPPORT}/bank_run.cpp
  DEPS animconv::export TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
