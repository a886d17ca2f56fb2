animconv_library(scene
  SOURCES scene.cpp personality.cpp world.cpp
  DEPS animconv::core)
