#include "speech/sayable.h"

#include "core/error.h"
#include "speech/f0_contour.h"

namespace animconv::speech {

namespace {

bool isLetterOrDigit(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

// A UTF-8 letter of ISO-8859-1 at text[i] (à è é ì ò ù, their capitals, ç, ñ ...): the lead
// byte 0xC3 and a second byte for U+00C0-U+00FF other than × and ÷.
bool isLatin1Letter(const std::string& text, size_t i) {
  if (i + 1 >= text.size() || static_cast<unsigned char>(text[i]) != 0xC3) return false;
  auto second = static_cast<unsigned char>(text[i + 1]);
  return second >= 0x80 && second <= 0xBF && second != 0x97 && second != 0xB7;
}

// Letters (of ISO-8859-1, the coding Festival's voices read: Italian's accented vowels) and
// digits, and the few marks Festival's English text rules read inside a word ("don't",
// "l'assegno", "fifty-dollar", "U.S.", "$50", "80%"). Anything else (other scripts, symbols,
// control characters) Festival would drop or spell out silently, so it is refused.
bool isSayableWord(const std::string& text) {
  bool any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (isLetterOrDigit(c) || isLatin1Letter(text, i)) {
      any = true;
      if (!isLetterOrDigit(c)) ++i;
      continue;
    }
    if (c != '\'' && c != '-' && c != '.' && c != '$' && c != '%') return false;
  }
  return any;
}

}  // namespace

std::string turnName(const language::Utterance& turn) {
  return "turn " + std::to_string(turn.index) + (turn.speaker.empty() ? "" : " (" + turn.speaker + ")");
}

void checkSayable(const language::Utterances& utterances, const JsonDocument* source) {
  for (size_t t = 0; t < utterances.turns.size(); ++t) {
    const auto& turn = utterances.turns[t];
    std::string name = "utterances.json: " + turnName(turn);
    bool anyWord = false;
    for (size_t p = 0; p < turn.phrases.size(); ++p) {
      const auto& phrase = turn.phrases[p];
      if (phrase.words.empty()) throw InputError(name + ": intonational phrase " + std::to_string(p) + " has no words");
      if (!isKnownBoundary(phrase.boundary))
        throw InputError(name + ": unknown boundary tone '" + phrase.boundary + "'; expected L-L%, H-H%, L-H% or H-L%");
      for (size_t i = 0; i < phrase.words.size(); ++i) {
        const auto& w = phrase.words[i];
        anyWord = true;
        const std::string cannot = "Festival cannot say the word '" + w.text + "' (expected letters, digits and ' - . $ %)";
        if (!isSayableWord(w.text) && source)
          source->nodeAt("/turns/" + std::to_string(t) + "/phrases/" + std::to_string(p) + "/words/" + std::to_string(i) +
                         "/text")
              .fail(cannot);
        if (!isSayableWord(w.text)) throw InputError(name + ": " + cannot);
        if (w.accent && !isKnownAccent(*w.accent))
          throw InputError(name + ": word '" + w.text + "' has an unknown pitch accent '" + *w.accent + "'");
      }
    }
    if (!anyWord) throw InputError(name + " is empty: it has no words to say");
  }
}

}  // namespace animconv::speech
