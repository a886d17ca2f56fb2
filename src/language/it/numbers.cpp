#include "language/it/numbers.h"

#include <cstdlib>

namespace animconv::language::it {

namespace {

const char* const kUnits[] = {"zero",    "uno",     "due",      "tre",         "quattro",    "cinque",  "sei",
                              "sette",   "otto",    "nove",     "dieci",       "undici",     "dodici",  "tredici",
                              "quattordici", "quindici", "sedici", "diciassette", "diciotto", "diciannove"};
const char* const kTens[] = {"", "", "venti", "trenta", "quaranta", "cinquanta", "sessanta", "settanta", "ottanta", "novanta"};

// 1..99: a ten drops its final vowel before uno and otto (ventuno, ventotto); a final tre
// takes its accent (ventitré).
std::string belowHundred(int n) {
  if (n < 20) return kUnits[n];
  std::string ten = kTens[n / 10];
  int unit = n % 10;
  if (unit == 0) return ten;
  if (unit == 1 || unit == 8) ten.pop_back();
  return ten + (unit == 3 ? "tré" : kUnits[unit]);
}

// 1..999: cento, duecento ... novecento; "cento" keeps its o before otto (centootto), as
// "centottanta" does not (the tens' rule above is for the units only).
std::string belowThousand(int n) {
  std::string out;
  int hundreds = n / 100, rest = n % 100;
  if (hundreds > 0) out = (hundreds > 1 ? std::string(kUnits[hundreds]) : "") + "cento";
  if (rest == 0) return out;
  std::string tail = hundreds > 0 && rest == 3 ? "tré" : belowHundred(rest);  // centotré
  if (hundreds > 0 && rest / 10 == 8) out.pop_back();                          // centottanta
  return out + tail;
}

// 1..999999, one word: mille, duemila, ventimila, duemilacinquecento.
std::string belowMillion(long long n) {
  int thousands = static_cast<int>(n / 1000), rest = static_cast<int>(n % 1000);
  std::string out;
  if (thousands == 1) out = "mille";
  else if (thousands > 1) out = belowThousand(thousands) + "mila";
  if (rest == 0) return out;
  std::string tail = belowThousand(rest);
  if (thousands > 0 && rest == 3) tail = "tré";
  return out + tail;
}

}  // namespace

std::string numberWords(long long n) {
  if (n < 0) return "";
  if (n == 0) return "zero";
  std::string out;
  auto add = [&](const std::string& w) { out += (out.empty() ? "" : " ") + w; };
  long long billions = n / 1000000000, millions = (n / 1000000) % 1000, rest = n % 1000000;
  if (billions > 0) add(billions == 1 ? "un miliardo" : numberWords(billions) + " miliardi");
  if (millions > 0) add(millions == 1 ? "un milione" : belowThousand(static_cast<int>(millions)) + " milioni");
  if (rest > 0) add(belowMillion(rest));
  return out;
}

std::string numberWords(const std::string& value) {
  if (value.empty() || value.size() > 15) return "";
  for (char c : value)
    if (c < '0' || c > '9') return "";
  return numberWords(std::atoll(value.c_str()));
}

}  // namespace animconv::language::it
