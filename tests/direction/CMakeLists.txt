# The direction stage: the idioms' rules on the bank scene directed through the real stages,
# the frames Embree renders with its shots, shots.json's reader and bad input.
animconv_test(direction
  SOURCES bank_run.cpp rules_test.cpp frames_test.cpp input_test.cpp group_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/../motion/animation_reading.cpp
  DEPS animconv::direction animconv::render OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF)
target_include_directories(test_direction PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
