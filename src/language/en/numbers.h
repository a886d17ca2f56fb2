#pragma once
// Numbers said as words: 80 -> "eighty", 1250 -> "one thousand two hundred fifty".
#include <string>

namespace animconv::language::en {

std::string numberWords(long long n);
// The number a string holds, said as words; "" when it is not a whole number.
std::string numberWords(const std::string& value);

}  // namespace animconv::language::en
