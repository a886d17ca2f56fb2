// Italian clauses from predicate frames and the verb group they share with the verb phrases:
// agreement with the subject, "non", the clitic, the modal "potere" (italian_grammar.h).
#include "core/error.h"
#include "language/it/italian_grammar.h"

namespace animconv::language::it {

namespace {

// The grammar's own verbs, by person (io, tu, lui/Lei, noi, voi, loro).
const std::vector<std::string>& auxiliaryForms(const std::string& infinitive, const std::string& form) {
  static const std::map<std::string, std::vector<std::string>> kPresent = {
      {"fare", {"faccio", "fai", "fa", "facciamo", "fate", "fanno"}},
      {"potere", {"posso", "puoi", "può", "possiamo", "potete", "possono"}},
      {"essere", {"sono", "sei", "è", "siamo", "siete", "sono"}}};
  static const std::map<std::string, std::vector<std::string>> kSubjunctive = {
      {"fare", {"faccia", "faccia", "faccia", "facciamo", "facciate", "facciano"}},
      {"potere", {"possa", "possa", "possa", "possiamo", "possiate", "possano"}},
      {"essere", {"sia", "sia", "sia", "siamo", "siate", "siano"}}};
  return (form == "subjunctive" ? kSubjunctive : kPresent).at(infinitive);
}

// An infinitive with its clitic attached: aiutare + mi = aiutarmi.
std::string withClitic(const std::string& infinitive, const std::string& clitic) {
  std::string stem = infinitive.empty() || infinitive.back() != 'e' ? infinitive : infinitive.substr(0, infinitive.size() - 1);
  std::string c = clitic;
  if (!c.empty()) c[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(c[0])));
  return stem + c;
}

}  // namespace

Token ItalianGrammar::auxiliary(const std::string& infinitive, const std::string& form, int person) {
  if (form == "verb") return word(infinitive, TokenKind::Function, infinitive);
  return word(auxiliaryForms(infinitive, form).at(static_cast<size_t>(person)), TokenKind::Function, infinitive);
}

Token ItalianGrammar::verb(const std::string& conceptName, const std::string& form, int person, Gender g, bool plural) {
  const scene::LexicalForms& f = italianForms(world_, conceptName);
  std::string text;
  if (form == "verb") {
    text = f.form("verb");
  } else if (form == "participle") {
    text = f.form("participle");
    if (text.size() > 1 && text.back() == 'o')
      text = text.substr(0, text.size() - 1) + (g == Gender::Feminine ? (plural ? "e" : "a") : (plural ? "i" : "o"));
  } else {
    const std::vector<std::string>* p = f.paradigm(form);
    if (!p || p->size() != 6)
      throw Error("the Italian verb of the concept '" + conceptName + "' needs its '" + form + "' (six persons)");
    text = (*p)[static_cast<size_t>(person)];
  }
  Token t = contentWord(text, conceptName, f.form("verb"));
  model_.concepts.insert(conceptName);
  return t;
}

Tokens ItalianGrammar::verbGroup(const std::string& conceptName, Mood mood, const std::string& modal, int person,
                                 const Tokens& clitic, size_t& verbIndex, bool subjunctive) {
  Tokens out;
  if (mood == Mood::Negative || modal == "cannot") out.push_back(word("non"));
  const bool infinitive = mood == Mood::Bare || mood == Mood::Infinitive;
  if (!infinitive) append(out, clitic);
  if (mood == Mood::Modal && modal != "will") {
    out.push_back(auxiliary("potere", "present", person));
    verbIndex = out.size();
    out.push_back(verb(conceptName, "verb", person));
    return out;
  }
  verbIndex = out.size();
  switch (mood) {
    case Mood::Imperative: out.push_back(verb(conceptName, "subjunctive", person)); break;
    case Mood::Lets: out.push_back(verb(conceptName, "present", FirstPlural)); break;
    case Mood::Bare:
    case Mood::Infinitive: {
      Token t = verb(conceptName, "verb", person);
      if (!clitic.empty()) t.word.text = withClitic(t.word.text, clitic.front().word.text);
      out.push_back(t);
      break;
    }
    // "will": the present, the usual Italian for what is about to happen (docs/dialogue.md).
    default: out.push_back(verb(conceptName, subjunctive ? "subjunctive" : "present", person));
  }
  return out;
}

Tokens ItalianGrammar::causative(Mood mood, const std::string& modal, int person, size_t& verbIndex) {
  Tokens out;
  if (mood == Mood::Negative || modal == "cannot") out.push_back(word("non"));
  if (mood == Mood::Modal && modal != "will") out.push_back(auxiliary("potere", "present", person));
  const std::string form = mood == Mood::Imperative                                           ? "subjunctive"
                           : mood == Mood::Bare || mood == Mood::Infinitive || (mood == Mood::Modal && modal != "will") ? "verb"
                                                                                              : "present";
  Token fare = auxiliary("fare", form, mood == Mood::Lets ? FirstPlural : person);
  Token get = contentWord(fare.word.text, "get", "fare");
  model_.concepts.insert("get");
  verbIndex = out.size();
  out.push_back(get);
  return out;
}

Tokens ItalianGrammar::roles(const std::vector<std::string>& frameRoles, const Atom& atom, const std::string& unit,
                             const std::vector<Atom>& description, const std::map<std::string, std::string>& types) {
  Tokens out;
  for (size_t i = 0; i < frameRoles.size(); ++i)
    if (isPrepositionRole(frameRoles[i]))
      append(out, prepositionalPhrase(frameRoles[i], atom[i + 1], description, types, unit));
  return out;
}

Tokens ItalianGrammar::clause(const Atom& atom, Mood mood, const std::vector<Atom>& description,
                              const std::map<std::string, std::string>& types, const std::string& modal) {
  const scene::Predicate& p = world_.predicate(atom[0]);
  auto arg = [&](const std::string& role) {
    int i = roleIndex(p.roles, role);
    return i < 0 ? std::string() : atom[static_cast<size_t>(i) + 1];
  };
  // "è", "non è", "può essere": the copula of the passive, adjective, noun and preposition frames.
  auto copula = [&](const std::string& subj) {
    Tokens out;
    if (mood == Mood::Negative || modal == "cannot") out.push_back(word("non"));
    if (mood == Mood::Modal && modal != "will") {
      out.push_back(auxiliary("potere", "present", person(subj)));
      out.push_back(auxiliary("essere", "verb", 0));
    } else {
      out.push_back(auxiliary("essere", "present", person(subj)));
    }
    return out;
  };
  Tokens out;
  if (!p.verb.empty() && !p.passive) {
    const std::string subj = arg("subject"), obj = arg("object");
    out = subject(subj, false, description, types, p.unit);
    const bool cliticObject = !obj.empty() && (obj == speaker_ || obj == addressee_);
    Tokens clitic;
    if (cliticObject) clitic.push_back(agentPronoun(obj, Case::Clitic));
    size_t verbIndex = 0;
    const size_t groupStart = out.size();
    append(out, verbGroup(p.verb, mood, modal, person(subj), clitic, verbIndex));
    const size_t verb = groupStart + verbIndex, objectBegin = out.size();
    if (!p.degree.empty()) {
      // "almeno cinquanta dollari": the degree's words, the last one carrying its concept.
      std::string words = italianForms(world_, p.degree).form("words");
      size_t space = words.rfind(' ');
      if (space != std::string::npos) out.push_back(word(words.substr(0, space)));
      out.push_back(contentWord(words.substr(space == std::string::npos ? 0 : space + 1), p.degree, ""));
      model_.concepts.insert(p.degree);
    }
    if (!obj.empty() && !cliticObject) append(out, nounPhrase(obj, true, description, types, p.unit));
    markObject(out, verb, objectBegin, out.size());
  } else {
    const std::string subj = p.passive ? arg("object") : arg("subject");
    out = subject(subj, false, description, types, p.unit);
    append(out, copula(subj));
    const Gender g = genderOf(subj);
    if (p.passive) {
      out.push_back(verb(p.verb, "participle", 0, g, person(subj) >= FirstPlural));
    } else if (!p.adjective.empty()) {
      append(out, adjective(p.adjective, g, person(subj) >= FirstPlural, "", ""));
    } else if (!p.noun.empty()) {
      const scene::LexicalForms& f = italianForms(world_, p.noun);
      const std::string noun = g == Gender::Feminine && !f.form("feminine").empty() ? f.form("feminine") : f.form("noun");
      const std::string article = articleFor(g, false, false, noun);
      if (!isElided(article)) out.push_back(word(article));
      out.push_back(contentWord(isElided(article) ? article + noun : noun, p.noun, f.form("noun")));
      model_.concepts.insert(p.noun);
    } else {
      append(out, prepositionalPhrase(p.preposition, atom[2], description, types, p.unit));
      return out;
    }
  }
  append(out, roles(p.roles, atom, p.unit, description, types));
  return out;
}

}  // namespace animconv::language::it
