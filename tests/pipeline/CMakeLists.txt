# End to end: `animconv run` on a short clip of the bank scene, checked from outside with
# ffprobe and ffmpeg (tests/support/media_probe.h).
animconv_test(pipeline
  SOURCES pipeline_test.cpp resume_test.cpp run_folder_test.cpp damaged_stage_files_test.cpp ${ANIMCONV_TEST_SUPPORT}/media_probe.cpp
  DEPS animconv::speech animconv::scene OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
