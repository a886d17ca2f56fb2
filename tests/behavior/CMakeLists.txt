# The behave stage (§4.2-4.10): gestures (the gesture nets, BML, the scene's own gestures), and
# face, lips, gaze and head (the facial signals, the dyad and group gaze nets, the bank's §2.1
# fragment) on synthetic timelines and on the real stages' speech.
animconv_test(behavior
  SOURCES synthetic_speech.cpp gesture_spec_test.cpp gesture_nets_test.cpp gesture_timing_test.cpp
          bml_test.cpp behave_cli_test.cpp bank_pipeline_test.cpp scene_gestures_test.cpp
          bank_scene.cpp lips_test.cpp face_signals_test.cpp dyad_test.cpp gaze_net_test.cpp
          bank_fragment.cpp bank_section21_test.cpp group_gaze_test.cpp italian_behave_test.cpp
  DEPS animconv::behavior animconv::patnet animconv::scene animconv::speech)

# Not a test: finds the seeds that show the whole §2.1 fragment (docs/face-gaze.md).
add_executable(bank-seed-search bank_seed_search.cpp bank_fragment.cpp)
target_link_libraries(bank-seed-search PRIVATE animconv::behavior animconv::scene animconv::speech fmt::fmt)
animconv_warnings(bank-seed-search)
