animconv_test(face
  SOURCES timeline_builder.cpp lips_test.cpp face_signals_test.cpp dyad_test.cpp gaze_net_test.cpp
          bank_fragment.cpp bank_section21_test.cpp
  DEPS animconv::behavior animconv::patnet animconv::scene animconv::speech)
