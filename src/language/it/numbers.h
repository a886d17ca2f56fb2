#pragma once
// Numbers said as Italian words: 50 -> "cinquanta", 23 -> "ventitré", 2500 ->
// "duemilacinquecento" (one word below a million), 1000000 -> "un milione". Festival's Italian
// front end reads them right; digits it would expand into words it renames, so none are sent.
#include <string>

namespace animconv::language::it {

std::string numberWords(long long n);
// The number a string holds, said as words; "" when it is not a whole number from 0 up.
std::string numberWords(const std::string& value);

}  // namespace animconv::language::it
