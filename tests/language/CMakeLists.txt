animconv_test(language
  SOURCES intonation_test.cpp third_person_test.cpp italian_test.cpp
  DEPS animconv::dialogue animconv::language animconv::scene)
