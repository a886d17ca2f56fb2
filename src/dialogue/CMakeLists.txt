animconv_library(dialogue
  SOURCES dialogue.cpp beliefs.cpp planner.cpp dialogue_acts.cpp agent.cpp pursue_goals.cpp hear.cpp plan_dialogue.cpp
  DEPS animconv::scene)
