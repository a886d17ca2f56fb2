animconv_test(dialogue
  SOURCES test_dialogue.cpp test_second_world.cpp test_cli.cpp test_group.cpp
  DEPS animconv::dialogue animconv::language animconv::scene)
