animconv_test(speech
  SOURCES pitch_tracker.cpp speech_measures.cpp test_speak_synthetic.cpp test_speak_errors.cpp
  DEPS animconv::speech animconv::scene)
