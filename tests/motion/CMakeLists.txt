animconv_test(motion
  SOURCES models_test.cpp kinematics_test.cpp gesture_space_test.cpp gesture_motion_test.cpp handshapes_test.cpp animation_glb_test.cpp
          synthetic_score.cpp ${ANIMCONV_TEST_SUPPORT}/animation_reading.cpp bank_animation_test.cpp blender_import_test.cpp
  DEPS animconv::motion animconv::speech)
