animconv_test(language
  SOURCES test_intonation.cpp test_third_person.cpp
  DEPS animconv::dialogue animconv::language animconv::scene)
