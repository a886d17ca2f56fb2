animconv_test(dialogue
  SOURCES dialogue_test.cpp second_world_test.cpp cli_test.cpp group_test.cpp
  DEPS animconv::dialogue animconv::language animconv::scene)
