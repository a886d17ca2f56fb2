animconv_library(scene
  SOURCES scene.cpp camera.cpp personality.cpp world.cpp world_parse.cpp motion_limits.cpp emblem.cpp gaze_table.cpp placement.cpp
  DEPS animconv::core fmt::fmt)
