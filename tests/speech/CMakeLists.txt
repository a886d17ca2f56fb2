animconv_test(speech
  SOURCES pitch_tracker.cpp speech_measures.cpp test_speak_synthetic.cpp test_speak_errors.cpp
          test_speak_bank.cpp test_f0_contour.cpp test_speak_group.cpp
  DEPS animconv::speech animconv::scene animconv::dialogue animconv::language)
