animconv_test(behavior
  SOURCES synthetic_speech.cpp gesture_spec_test.cpp gesture_nets_test.cpp gesture_timing_test.cpp
          bml_test.cpp behave_cli_test.cpp bank_pipeline_test.cpp scene_gestures_test.cpp
  DEPS animconv::behavior animconv::patnet animconv::scene animconv::speech)
