animconv_library(scene
  SOURCES scene.cpp camera.cpp personality.cpp world.cpp motion_limits.cpp
  DEPS animconv::core fmt::fmt)
