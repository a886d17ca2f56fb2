animconv_test(video
  SOURCES media_probe.cpp synthetic_media.cpp test_mp4_writer.cpp test_mux.cpp test_segments.cpp test_subtitles.cpp
          test_score_picture.cpp
  DEPS animconv::video OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
