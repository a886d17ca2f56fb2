animconv_library(speech
  SOURCES timeline.cpp
  DEPS animconv::core animconv::language)
