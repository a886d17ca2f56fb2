# Parallel Transition Networks (§4.3): a general engine the gesture and gaze nets build on.
animconv_library(patnet
  SOURCES net.cpp scheduler.cpp trace.cpp
  DEPS animconv::core)
