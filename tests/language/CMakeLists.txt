animconv_test(language
  SOURCES test_intonation.cpp
  DEPS animconv::dialogue animconv::language animconv::scene)
