animconv_library(behavior
  SOURCES score.cpp
  DEPS animconv::core animconv::scene animconv::speech)
