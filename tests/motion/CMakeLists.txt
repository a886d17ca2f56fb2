animconv_test(motion
  SOURCES test_models.cpp test_kinematics.cpp test_gesture_space.cpp test_gesture_motion.cpp test_handshapes.cpp test_animation_glb.cpp
          synthetic_score.cpp animation_reading.cpp test_bank_animation.cpp test_blender_import.cpp
  DEPS animconv::motion animconv::speech)
