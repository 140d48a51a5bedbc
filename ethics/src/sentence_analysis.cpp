#include "sentence_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dynlab/ethics/text.hpp"

namespace dynlab::ethics::analysis {

namespace {

std::vector<std::string> token_parts(const std::string& token);

}  // namespace

bool names_any(const std::string& token, const std::set<std::string>& forms) {
  for (const std::string& part : token_parts(token))
    if (forms.count(part)) return true;
  return false;
}


namespace {

/// A token made comparable: possessives dropped ("worker's" -> "worker").
std::string base_token(const std::string& w) {
  if (w.size() > 2 && w.compare(w.size() - 2, 2, "'s") == 0) return w.substr(0, w.size() - 2);
  if (!w.empty() && w.back() == '\'') return w.substr(0, w.size() - 1);
  return w;
}

/// The token and, for a hyphenated one, its parts ("transparency-related" -> itself, transparency,
/// related).
std::vector<std::string> token_parts(const std::string& token) {
  std::vector<std::string> parts{token};
  if (token.find('-') == std::string::npos) return parts;
  std::size_t start = 0;
  while (start <= token.size()) {
    const std::size_t end = std::min(token.find('-', start), token.size());
    if (end > start) parts.push_back(token.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

bool same_word(const std::string& token, const std::string& term_word, bool allow_plural) {
  if (token == term_word) return true;
  if (!allow_plural) return false;
  if (token == term_word + "s" || token == term_word + "es") return true;
  return term_word.size() > 1 && term_word.back() == 'y' &&
         token == term_word.substr(0, term_word.size() - 1) + "ies";
}


/// Marks the tokens covered by any of the phrases; returns whether one matched.
bool mark_phrases(const std::vector<std::string>& tokens,
                  const std::vector<std::vector<std::string>>& phrases,
                  std::vector<bool>& covered) {
  bool any = false;
  for (const auto& phrase : phrases) {
    if (phrase.empty() || phrase.size() > tokens.size()) continue;
    for (std::size_t i = 0; i + phrase.size() <= tokens.size(); ++i) {
      bool match = true;
      for (std::size_t k = 0; k < phrase.size() && match; ++k)
        match = same_word(tokens[i + k], phrase[k], k + 1 == phrase.size());
      if (!match) continue;
      any = true;
      for (std::size_t k = 0; k < phrase.size(); ++k) covered[i + k] = true;
    }
  }
  return any;
}

std::string joined(const std::vector<std::string>& tokens) {
  std::string s = " ";
  for (const auto& t : tokens) s += t + " ";
  return s;
}


}  // namespace

Context make_context(const Catalogue& catalogue, const Scenario& scenario) {
  Context c;
  for (const std::string& t : scenario.all_terms()) {
    std::vector<std::string> w;
    for (const auto& x : words(t)) w.push_back(base_token(x));
    if (!w.empty()) c.terms.push_back(std::move(w));
  }
  for (const Entry& p : catalogue.vocabulary.principles) {
    c.forms[p.id] = std::set<std::string>(p.forms.begin(), p.forms.end());
    c.all_forms.insert(p.forms.begin(), p.forms.end());
  }
  std::string own = scenario.situation + " . " + scenario.summary + " . " + scenario.title;
  for (const auto& q : scenario.questions) own += " . " + q;
  for (const auto& group : {scenario.principles, scenario.impacts})
    for (const Reference& r : group) own += " . " + r.note;
  for (const Stakeholder& h : scenario.stakeholders) own += " . " + h.description;
  std::vector<std::string> t;
  for (const auto& x : words(own)) t.push_back(base_token(x));
  c.scenario_text = joined(t);
  c.clause_words = &catalogue.vocabulary.clause_words;
  c.consequence_words = &catalogue.vocabulary.consequence_words;
  c.max_principle_share = catalogue.rubric.parameter("principles", "max-principle-share", 0.2);
  c.min_words = static_cast<int>(catalogue.rubric.parameter("principles", "min-sentence-words", 6));
  c.max_share = catalogue.rubric.parameter("principles", "max-keyword-share", 0.5);
  return c;
}

std::vector<Analysed> analyse(const Reflection& reflection) {
  std::vector<Analysed> out;
  for (std::size_t q = 0; q < reflection.answers.size(); ++q) {
    for (const std::string& s : sentences(reflection.answers[q])) {
      Analysed a;
      a.text = s;
      a.raw = words(s);
      for (const auto& w : a.raw) a.tokens.push_back(base_token(w));
      a.question = static_cast<int>(q) + 1;
      out.push_back(std::move(a));
    }
  }
  return out;
}

/// Why a sentence naming the principle does not tie it to the scenario ("" when it does).
std::string disqualification(const Analysed& a, const Context& c) {
  const std::size_t n = a.tokens.size();
  std::vector<bool> keyword(n, false);
  const bool has_term = mark_phrases(a.tokens, c.terms, keyword);
  for (std::size_t i = 0; i < n; ++i)
    if (names_any(a.tokens[i], c.all_forms)) keyword[i] = true;
  if (!has_term) return "it names none of the scenario's stakeholders or terms";
  int principles_named = 0;
  for (const auto& [id, forms] : c.forms)
    principles_named += std::any_of(a.tokens.begin(), a.tokens.end(),
                                    [&](const std::string& w) { return names_any(w, forms); });
  if (principles_named > 2) return "it lists principles rather than applying one";
  if (static_cast<int>(n) < c.min_words)
    return fmt::format("it is too short to apply the principle ({} words)", n);
  if (!reads_as_clause(a.raw, *c.clause_words)) return "it does not read as a sentence (no verb)";
  bool follows = false;  // a consequence word outside the scenario's terms ("safety officer" is a person)
  for (std::size_t i = 0; i < n && !follows; ++i) follows = !keyword[i] && c.consequence_words->count(a.raw[i]) > 0;
  if (!follows)
    return "it does not say what follows for anyone: no reason, condition or consequence "
           "(because, if, could, must, risks, ...)";
  const auto keywords = static_cast<double>(std::count(keyword.begin(), keyword.end(), true));
  if (keywords > c.max_share * static_cast<double>(n))
    return "it is mostly keywords (principle names and scenario terms)";
  if (n >= 4 && c.scenario_text.find(joined(a.tokens)) != std::string::npos)
    return "it is copied from the scenario";
  return "";
}

bool reads_as_clause(const std::vector<std::string>& raw_words, const std::set<std::string>& clause_words) {
  return std::any_of(raw_words.begin(), raw_words.end(),
                     [&](const std::string& w) { return clause_words.count(w) > 0; });
}

bool reads_as_prose(const std::vector<std::string>& raw_words, const Vocabulary& vocabulary,
                    double min_function_share) {
  if (raw_words.empty() || !reads_as_clause(raw_words, vocabulary.clause_words)) return false;
  const auto joining = std::count_if(raw_words.begin(), raw_words.end(),
                                     [&](const std::string& w) { return vocabulary.function_words.count(w) > 0; });
  return static_cast<double>(joining) >= min_function_share * static_cast<double>(raw_words.size());
}

std::map<int, std::string> stuffed_answers(const std::vector<Analysed>& all, const Context& c) {
  std::map<int, std::pair<int, int>> counts;  // question -> principle names, words of 4+ letters
  for (const Analysed& a : all)
    for (const std::string& w : a.tokens) {
      if (w.size() < 4) continue;
      counts[a.question].second += 1;
      counts[a.question].first += names_any(w, c.all_forms);
    }
  std::map<int, std::string> out;
  for (const auto& [question, n] : counts)
    if (n.first > c.max_principle_share * n.second)
      out[question] = fmt::format("its answer is mostly principle names ({} of its {} words of four letters "
                                  "or more)", n.first, n.second);
  return out;
}

/// The sentence with every principle name masked and articles dropped: the "frame" that rule 7
/// compares.
std::string frame(const Analysed& a, const Context& c) {
  std::vector<std::string> t;
  for (const std::string& w : a.tokens) {
    if (w == "a" || w == "an" || w == "the") continue;  // "a transparent" / "an accountable"
    t.push_back(names_any(w, c.all_forms) ? std::string("<principle>") : w);
  }
  return joined(t);
}


}  // namespace dynlab::ethics::analysis
