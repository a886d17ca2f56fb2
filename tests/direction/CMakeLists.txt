# The direction stage: the idioms' rules on the bank scene directed through the real stages,
# the frames Embree renders with its shots, shots.json's reader and bad input.
animconv_test(direction
  SOURCES rules_test.cpp frames_test.cpp input_test.cpp group_test.cpp plate_files_test.cpp
          ${ANIMCONV_TEST_SUPPORT}/bank_run.cpp ${ANIMCONV_TEST_SUPPORT}/animation_reading.cpp
  DEPS animconv::direction animconv::render OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF)
