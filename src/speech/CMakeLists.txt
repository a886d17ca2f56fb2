animconv_library(speech
  SOURCES timeline.cpp festival_engine.cpp f0_contour.cpp sayable.cpp phrase_synthesis.cpp
          wav_file.cpp voice_settings.cpp synthesize.cpp
  DEPS animconv::core animconv::language animconv::scene Festival::Festival PkgConfig::LIBAV)
