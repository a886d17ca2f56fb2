animconv_test(motion
  SOURCES test_models.cpp test_kinematics.cpp test_gesture_motion.cpp test_animation_glb.cpp
  DEPS animconv::motion)
