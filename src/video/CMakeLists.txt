# The muxer (frames + speech.wav -> MP4 through libav*), the subtitles and the score picture.
animconv_library(video
  SOURCES libav_error.cpp clip.cpp speech_audio.cpp h264_encoder.cpp segment_encoder.cpp encoded_segment.cpp
          mp4_writer.cpp mp4_info.cpp mux.cpp frame_stream.cpp subtitles.cpp
          score_layout.cpp score_canvas.cpp score_picture.cpp
  DEPS animconv::core animconv::speech animconv::behavior animconv::direction PkgConfig::LIBAV TBB::tbb
       Freetype::Freetype Fontconfig::Fontconfig)
