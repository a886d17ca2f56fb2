animconv_library(language
  SOURCES utterances.cpp
  DEPS animconv::scene)
