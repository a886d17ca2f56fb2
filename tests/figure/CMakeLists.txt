animconv_test(figure
  SOURCES figure_model_test.cpp kinematics_test.cpp committed_models_test.cpp face_targets_test.cpp gltf_reading.cpp
  DEPS animconv::figure)
