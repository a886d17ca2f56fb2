# Gesture (§4.2-4.4) and face, gaze and head (§4.6-4.10) generators share this library;
# every .cpp in the folder belongs to it.
file(GLOB BEHAVIOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
animconv_library(behavior
  SOURCES ${BEHAVIOR_SOURCES}
  DEPS animconv::core animconv::scene animconv::speech animconv::patnet glm::glm)
