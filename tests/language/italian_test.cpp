// The Italian grammar (src/language/it/): articles, contraction and number words as rules,
// agreement and the bank's turns through the real planner and realizer, the same acts as
// the English bank turn for turn.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "dialogue/plan_dialogue.h"
#include "language/it/articles.h"
#include "language/it/numbers.h"
#include "language/realize.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::language::it;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// banca.json with some lexicon entries' Italian words replaced.
scene::Scene bancaWith(const nlohmann::json& italian) {
  nlohmann::json j = nlohmann::json::parse(readText("scenes/banca.json"));
  for (const auto& [conceptName, words] : italian.items()) j["world"]["lexicon"][conceptName]["it"] = words;
  return scene::loadSceneText(j.dump(2), "banca-variant.json");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("Italian articles by gender, number, definiteness and the next word's sound") {
  const Gender m = Gender::Masculine, f = Gender::Feminine;
  CHECK(articleFor(m, false, true, "conto") == "il");
  CHECK(articleFor(m, false, true, "assegno") == "l'");
  CHECK(articleFor(m, false, true, "sportello") == "lo");
  CHECK(articleFor(m, false, true, "zaino") == "lo");
  CHECK(articleFor(m, false, true, "gnomo") == "lo");
  CHECK(articleFor(m, false, true, "psicologo") == "lo");
  CHECK(articleFor(m, true, true, "assegni") == "gli");
  CHECK(articleFor(m, true, true, "sportelli") == "gli");
  CHECK(articleFor(m, true, true, "conti") == "i");
  CHECK(articleFor(f, false, true, "banca") == "la");
  CHECK(articleFor(f, false, true, "agenzia") == "l'");
  CHECK(articleFor(f, true, true, "banche") == "le");
  CHECK(articleFor(m, false, false, "assegno") == "un");
  CHECK(articleFor(m, false, false, "sportello") == "uno");
  CHECK(articleFor(f, false, false, "banca") == "una");
  CHECK(articleFor(f, false, false, "agenzia") == "un'");
  CHECK(articleFor(f, false, false, "àncora") == "un'");  // an accented initial vowel (UTF-8)
}

TEST_CASE("di, a, da, in, su contract with the definite article, per does not") {
  CHECK(contractPreposition("di", "il") == "del");
  CHECK(contractPreposition("a", "l'") == "all'");
  CHECK(contractPreposition("su", "il") == "sul");
  CHECK(contractPreposition("in", "la") == "nella");
  CHECK(contractPreposition("da", "gli") == "dagli");
  CHECK(contractPreposition("di", "i") == "dei");
  CHECK(contractPreposition("a", "le") == "alle");
  CHECK(contractPreposition("per", "il").empty());
  CHECK(contractPreposition("a", "un").empty());
}

TEST_CASE("Italian number words") {
  CHECK(numberWords(1) == "uno");
  CHECK(numberWords(8) == "otto");
  CHECK(numberWords(21) == "ventuno");
  CHECK(numberWords(23) == "ventitré");
  CHECK(numberWords(28) == "ventotto");
  CHECK(numberWords(50) == "cinquanta");
  CHECK(numberWords(80) == "ottanta");
  CHECK(numberWords(100) == "cento");
  CHECK(numberWords(103) == "centotré");
  CHECK(numberWords(108) == "centootto");
  CHECK(numberWords(180) == "centottanta");
  CHECK(numberWords(500) == "cinquecento");
  CHECK(numberWords(1000) == "mille");
  CHECK(numberWords(2000) == "duemila");
  CHECK(numberWords(2500) == "duemilacinquecento");
  CHECK(numberWords(1000000) == "un milione");
  CHECK(numberWords(3000000) == "tre milioni");
  CHECK(numberWords(std::string("12.5")).empty());
}

TEST_CASE("banca: the same acts as the English bank, turn for turn") {
  const scene::Scene en = scene::loadScene("scenes/bank.json");
  const scene::Scene it = scene::loadScene("scenes/banca.json");
  const auto a = dialogue::planDialogue(en), b = dialogue::planDialogue(it);
  REQUIRE(a.turns.size() == b.turns.size());
  REQUIRE(a.turns.size() >= 10);
  // The Italian agents are the English ones renamed; the planner never reads the lexicon.
  auto renamed = [](std::string s) {
    for (const auto& [from, to] : {std::pair{"Gilbert", "Gilda"}, std::pair{"George", "Giorgio"}})
      for (size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, std::string(from).size(), to);
    return s;
  };
  for (size_t i = 0; i < a.turns.size(); ++i) {
    INFO("turn " << i);
    CHECK(renamed(a.turns[i].speaker) == b.turns[i].speaker);
    CHECK(renamed(a.turns[i].addressee) == b.turns[i].addressee);
    CHECK(a.turns[i].act == b.turns[i].act);
    CHECK(renamed(nlohmann::json(a.turns[i].content).dump()) == nlohmann::json(b.turns[i].content).dump());
  }
}

TEST_CASE("banca: polar questions in the order of statements, Lei, Sì, e poi, accents on the Italian words") {
  const scene::Scene it = scene::loadScene("scenes/banca.json");
  const auto u = language::realize(it, dialogue::planDialogue(it));
  CHECK(u.language == "it");
  const auto t = lines(language::transcript(u));
  REQUIRE(t.size() == 12);
  CHECK(t[0] == "Giorgio: Mi aiuta a ottenere cinquanta dollari?");
  CHECK(t[1] == "Gilda: Ha un assegno in bianco?");
  CHECK(t[2] == "Giorgio: Sì, ho un assegno in bianco.");
  CHECK(t[3] == "Gilda: Ha un conto per l'assegno?");
  CHECK(t[5] == "Gilda: Il conto contiene almeno cinquanta dollari?");
  CHECK(t[6] == "Giorgio: Sì, il conto contiene ottanta dollari.");
  CHECK(t[7] == "Gilda: Faccia intestare l'assegno a Lei per cinquanta dollari e poi posso prelevare cinquanta "
                "dollari per Lei.");
  CHECK(t[8] == "Giorgio: Va bene, facciamo intestare l'assegno a me per cinquanta dollari.");
  CHECK(t[9] == "Gilda: Può compilare l'assegno.");
  CHECK(t[10] == "Giorgio: Aspetto che Lei prelevi cinquanta dollari per me.");
  // Only the tune marks the question: H-H% and the low nucleus of the Italian polar question.
  const auto& q = u.turns[1];
  CHECK(q.mood == "question");
  CHECK(q.phrases.back().boundary == "H-H%");
  REQUIRE(q.phrases.back().nucleus >= 0);
  CHECK(q.phrases.back().words[static_cast<size_t>(q.phrases.back().nucleus)].accent == "L*");
  // The statement after "Sì," has the same words and falls.
  CHECK(u.turns[2].phrases.front().boundary == "L-L%");
  CHECK(u.turns[2].phrases.back().boundary == "L-L%");
  // "e poi": its own continuation phrase, the accent on "poi", the pauses around it.
  const auto& plan = u.turns[7].phrases;
  REQUIRE(plan.size() == 3);
  CHECK(plan[1].words.size() == 2);
  CHECK(plan[1].words[1].text == "poi");
  CHECK(plan[1].words[1].accent == "H*");
  CHECK(plan[0].pauseAfter == Approx(0.25));
  CHECK(plan[1].pauseAfter == Approx(0.25));
  // The elided article and its noun are one word, which keeps the noun's concept.
  bool elided = false;
  for (const auto& w : u.turns[3].phrases.back().words)
    if (w.text == "l'assegno") elided = w.conceptName == "check";
  CHECK(elided);
}

TEST_CASE("Italian agreement follows the lexicon's genders: a feminine noun, an -o adjective, s + consonant") {
  const scene::Scene s = bancaWith({{"check", {{"noun", "carta"}, {"plural", "carte"}, {"gender", "f"}}},
                                    {"blank", {{"adjective", "nuovo"}}},
                                    {"account", {{"noun", "sportello"}, {"plural", "sportelli"}, {"gender", "m"}}}});
  const auto t = lines(language::transcript(language::realize(s, dialogue::planDialogue(s))));
  REQUIRE(t.size() == 12);
  CHECK(t[1] == "Gilda: Ha una carta nuova?");
  CHECK(t[3] == "Gilda: Ha uno sportello per la carta?");
  CHECK(t[5] == "Gilda: Lo sportello contiene almeno cinquanta dollari?");
  CHECK(t[7].rfind("Gilda: Faccia intestare la carta a Lei", 0) == 0);
  // An adjective the lexicon puts before its noun.
  const scene::Scene before = bancaWith({{"blank", {{"adjective", "buono"}, {"position", "before"}}}});
  CHECK(lines(language::transcript(language::realize(before, dialogue::planDialogue(before))))[1] ==
        "Gilda: Ha un buono assegno?");
}

TEST_CASE("English scenes write no language field: their utterances are as before") {
  const scene::Scene en = scene::loadScene("scenes/bank.json");
  const auto u = language::realize(en, dialogue::planDialogue(en));
  CHECK(u.language == "en");
  CHECK(nlohmann::json(u).count("language") == 0);
  CHECK(nlohmann::json(language::realize(scene::loadScene("scenes/banca.json"),
                                         dialogue::planDialogue(scene::loadScene("scenes/banca.json"))))["language"] == "it");
}
