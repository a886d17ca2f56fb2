# End to end: `animconv run` on a short clip of the bank scene, checked from outside with
# ffprobe and ffmpeg. The clip helpers are shared with tests/video.
animconv_test(pipeline
  SOURCES test_pipeline.cpp test_resume.cpp test_run_folder.cpp test_damaged_stage_files.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../video/media_probe.cpp
  DEPS animconv::speech animconv::scene OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
target_include_directories(test_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../video)
