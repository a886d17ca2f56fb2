#include "language/en/numbers.h"

#include <cmath>
#include <cstdlib>

namespace animconv::language::en {

namespace {
const char* kOnes[] = {"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
                       "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
                       "seventeen", "eighteen", "nineteen"};
const char* kTens[] = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};

std::string belowThousand(long long n) {
  std::string out;
  if (n >= 100) {
    out = std::string(kOnes[n / 100]) + " hundred";
    n %= 100;
    if (n == 0) return out;
    out += " ";
  }
  if (n < 20) return out + kOnes[n];
  out += kTens[n / 10];
  if (n % 10) out += std::string("-") + kOnes[n % 10];
  return out;
}
}  // namespace

std::string numberWords(long long n) {
  if (n < 0) return "minus " + numberWords(-n);
  if (n < 1000) return belowThousand(n);
  static const std::pair<long long, const char*> kScales[] = {
      {1000000000000LL, "trillion"}, {1000000000LL, "billion"}, {1000000LL, "million"}, {1000LL, "thousand"}};
  std::string out;
  for (const auto& [scale, name] : kScales) {
    if (n >= scale) {
      out += (out.empty() ? "" : " ") + belowThousand(n / scale) + " " + name;
      n %= scale;
    }
  }
  if (n) out += " " + belowThousand(n);
  return out;
}

std::string numberWords(const std::string& value) {
  char* end = nullptr;
  double v = std::strtod(value.c_str(), &end);
  if (!end || *end || v != std::floor(v) || std::fabs(v) > 1e15) return "";
  return numberWords(static_cast<long long>(v));
}

}  // namespace animconv::language::en
