# The Jack-like figure: the generator of models/*.glb and the loader motion uses.
animconv_library(figure
  SOURCES anthropometry.cpp skeleton.cpp mesh.cpp primitives.cpp segments.cpp face_geometry.cpp
          face_targets.cpp head.cpp gltf_buffer.cpp gltf_writer.cpp generator.cpp figure_model.cpp kinematics.cpp
  DEPS animconv::core glm::glm TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

add_executable(animconv-make-models make_models_main.cpp)
target_link_libraries(animconv-make-models PRIVATE animconv::figure CLI11::CLI11)
animconv_warnings(animconv-make-models)
