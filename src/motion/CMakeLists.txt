# Motion (§4.5, §4.10): score.json and the figure models -> poses at every frame ->
# animation.glb. Every .cpp in the folder belongs to the library.
file(GLOB MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
animconv_library(motion
  SOURCES ${MOTION_SOURCES}
  DEPS animconv::core animconv::scene animconv::behavior animconv::figure glm::glm TinyGLTF::TinyGLTF)
