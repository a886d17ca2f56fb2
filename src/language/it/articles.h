#pragma once
// The Italian article, chosen by the noun's gender and number, definiteness and the sound the
// next word begins with, and its contraction with a preceding preposition (del, all', sul).
#include <string>

namespace animconv::language::it {

enum class Gender { Masculine, Feminine };

// "il", "lo", "l'", "i", "gli", "la", "le", "un", "uno", "una", "un'"; "" for an indefinite
// plural, which Italian says without one ("ha assegni?").
std::string articleFor(Gender gender, bool plural, bool definite, const std::string& nextWord);
// An article that ends in an apostrophe is written together with the next word ("l'assegno").
bool isElided(const std::string& article);
// di, a, da, in, su + a definite article make one word ("del", "all'", "sulla"); other
// prepositions and articles stay two. Returns "" when they do not contract.
std::string contractPreposition(const std::string& preposition, const std::string& article);
// Starts with a vowel or a silent h, as Italian elision and euphony hear it (UTF-8 aware).
bool startsWithVowel(const std::string& word);

}  // namespace animconv::language::it
