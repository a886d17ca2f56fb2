animconv_test(speech
  SOURCES pitch_tracker.cpp speech_measures.cpp speak_synthetic_test.cpp speak_errors_test.cpp
          speak_bank_test.cpp f0_contour_test.cpp speak_group_test.cpp speak_italian_test.cpp
  DEPS animconv::speech animconv::scene animconv::dialogue animconv::language)
