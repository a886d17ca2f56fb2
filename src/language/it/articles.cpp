#include "language/it/articles.h"

#include <cctype>

namespace animconv::language::it {

namespace {

bool isVowelLetter(char c) { return std::string("aeiouAEIOU").find(c) != std::string::npos; }

// The masculine forms lo, gli, uno come before s + consonant, z, gn, ps, pn, x, y and i + vowel
// (a semivowel): "lo sportello", "gli zii", "uno psicologo".
bool takesLo(const std::string& w) {
  if (w.empty()) return false;
  auto at = [&](size_t i) { return i < w.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(w[i]))) : '\0'; };
  char a = at(0), b = at(1);
  if (a == 's') return b != '\0' && !isVowelLetter(b);
  if (a == 'z' || a == 'x' || a == 'y') return true;
  if (a == 'g' && b == 'n') return true;
  if (a == 'p' && (b == 's' || b == 'n')) return true;
  if (a == 'i') return isVowelLetter(b);
  return false;
}

}  // namespace

bool startsWithVowel(const std::string& w) {
  if (w.empty()) return false;
  if (isVowelLetter(w[0]) || w[0] == 'h' || w[0] == 'H') return true;
  // UTF-8 à è é ì í ò ó ù ú and their capitals: lead byte 0xC3.
  return static_cast<unsigned char>(w[0]) == 0xC3;
}

std::string articleFor(Gender gender, bool plural, bool definite, const std::string& next) {
  const bool vowel = startsWithVowel(next) && !takesLo(next);
  if (gender == Gender::Masculine) {
    if (definite) {
      if (plural) return takesLo(next) || vowel ? "gli" : "i";
      return takesLo(next) ? "lo" : vowel ? "l'" : "il";
    }
    if (plural) return "";
    return takesLo(next) ? "uno" : "un";
  }
  if (definite) return plural ? "le" : vowel ? "l'" : "la";
  if (plural) return "";
  return vowel ? "un'" : "una";
}

bool isElided(const std::string& article) { return !article.empty() && article.back() == '\''; }

std::string contractPreposition(const std::string& preposition, const std::string& article) {
  static const char* const kStems[][2] = {{"di", "de"}, {"a", "a"}, {"da", "da"}, {"in", "ne"}, {"su", "su"}};
  std::string stem;
  for (const auto& s : kStems)
    if (preposition == s[0]) stem = s[1];
  if (stem.empty()) return "";
  if (article == "il") return stem + "l";
  if (article == "i") return stem + "i";
  if (article == "gli") return stem + "gli";
  if (article == "lo" || article == "la" || article == "le" || article == "l'") return stem + "l" + article;
  return "";
}

}  // namespace animconv::language::it
