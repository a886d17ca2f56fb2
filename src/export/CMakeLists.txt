# The whole scene as one glTF file (animconv export): animation.glb's figures and animation,
# the set the renderer builds, its lights (KHR_lights_punctual) and shots.json's camera.
animconv_library(export
  SOURCES gltf_buffer.cpp scene_glb.cpp
  DEPS animconv::core animconv::scene animconv::direction animconv::render TinyGLTF::TinyGLTF glm::glm fmt::fmt)
