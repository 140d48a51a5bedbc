// The sentence analysis behind the principles check (grading.hpp's rules 1–7): words made
// comparable, the scenario's terms and principle names marked in a sentence, and why a sentence
// naming a principle does or does not tie it to the scenario. Internal to the ethics library.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/reflection.hpp"

namespace dynlab::ethics::analysis {

/// One sentence of an answer, split into words.
struct Analysed {
  std::string text;
  std::vector<std::string> raw;     ///< words()
  std::vector<std::string> tokens;  ///< base_token of each
  int question = 0;
};

/// What the principles check needs from a scenario: its term phrases, every principle's forms,
/// and its own text (to recognise copied sentences).
struct Context {
  std::vector<std::vector<std::string>> terms;
  std::map<std::string, std::set<std::string>> forms;  ///< principle id -> forms
  std::set<std::string> all_forms;
  std::string scenario_text;  ///< joined tokens of the situation, questions and notes
  const std::set<std::string>* clause_words = nullptr;       ///< the vocabulary's <clause-words>
  const std::set<std::string>* consequence_words = nullptr;  ///< the vocabulary's <consequence-words>
  int min_words = 6;
  double max_share = 0.5;
  double max_principle_share = 0.2;  ///< of an answer's words of four letters or more (rule 9)
};

Context make_context(const Catalogue& catalogue, const Scenario& scenario);

/// Every sentence of every answer, in order.
std::vector<Analysed> analyse(const Reflection& reflection);

/// True when the token, or a part of a hyphenated token, is one of `forms`.
bool names_any(const std::string& token, const std::set<std::string>& forms);

/// Why a sentence naming a principle does not tie it to the scenario (rules 2–6 and 8; "" when it
/// does).
std::string disqualification(const Analysed& sentence, const Context& context);

/// Rule 9, per answer (by question number): why no sentence of it counts, when principle names
/// are more than max_principle_share of its words of four letters or more. Answers not stuffed
/// are absent.
std::map<int, std::string> stuffed_answers(const std::vector<Analysed>& all, const Context& context);

/// Whether a run of words reads as a clause: it holds one of the vocabulary's <clause-words>.
bool reads_as_clause(const std::vector<std::string>& raw_words, const std::set<std::string>& clause_words);

/// Whether a sentence is prose, not a list of nouns: it reads as a clause and at least
/// `min_function_share` of its words are the vocabulary's <function-words> (the, of, and, ...).
bool reads_as_prose(const std::vector<std::string>& raw_words, const Vocabulary& vocabulary,
                    double min_function_share);

/// The sentence with every principle name masked and articles dropped: what rule 7 compares.
std::string frame(const Analysed& sentence, const Context& context);

}  // namespace dynlab::ethics::analysis
