animconv_library(language
  SOURCES utterances.cpp numbers.cpp grammar.cpp grammar_phrases.cpp sentences.cpp
          information_structure.cpp intonation.cpp realize.cpp
  DEPS animconv::scene animconv::dialogue)
