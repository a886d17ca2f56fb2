animconv_library(scene
  SOURCES scene.cpp personality.cpp world.cpp motion_limits.cpp
  DEPS animconv::core)
