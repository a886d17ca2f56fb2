animconv_test(video
  SOURCES ${ANIMCONV_TEST_SUPPORT}/media_probe.cpp synthetic_media.cpp mp4_writer_test.cpp mux_test.cpp segments_test.cpp subtitles_test.cpp
          score_picture_test.cpp score_canvas_test.cpp
  DEPS animconv::video OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
