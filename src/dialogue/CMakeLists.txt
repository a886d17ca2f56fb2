animconv_library(dialogue
  SOURCES dialogue.cpp beliefs.cpp planner.cpp agent.cpp plan_dialogue.cpp
  DEPS animconv::scene)
