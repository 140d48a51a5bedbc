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
  const std::set<std::string>* clause_words = nullptr;  ///< the vocabulary's <clause-words>
  int min_words = 6;
  double max_share = 0.5;
};

Context make_context(const Catalogue& catalogue, const Scenario& scenario);

/// Every sentence of every answer, in order.
std::vector<Analysed> analyse(const Reflection& reflection);

/// True when the token, or a part of a hyphenated token, is one of `forms`.
bool names_any(const std::string& token, const std::set<std::string>& forms);

/// Why a sentence naming a principle does not tie it to the scenario (rules 2–6; "" when it does).
std::string disqualification(const Analysed& sentence, const Context& context);

/// The sentence with every principle name masked and articles dropped: what rule 7 compares.
std::string frame(const Analysed& sentence, const Context& context);

}  // namespace dynlab::ethics::analysis
