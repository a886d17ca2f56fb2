animconv_library(language
  SOURCES utterances.cpp grammar_base.cpp sentences.cpp information_structure.cpp intonation.cpp
          languages.cpp realize.cpp
          en/noun_phrase.cpp en/clause.cpp en/verb_phrase.cpp en/numbers.cpp
          it/articles.cpp it/numbers.cpp it/lexicon.cpp it/noun_phrase.cpp it/clause.cpp it/verb_phrase.cpp
  DEPS animconv::scene animconv::dialogue)
