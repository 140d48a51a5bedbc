#include <algorithm>
#include <map>

#include "dynlab/ethics/grading.hpp"
#include "sentence_analysis.hpp"

namespace dynlab::ethics {

using namespace analysis;

std::vector<PrincipleEvidence> principle_evidence(const Catalogue& catalogue,
                                                  const Scenario& scenario,
                                                  const Reflection& reflection,
                                                  const std::vector<std::string>& principles) {
  const Context c = make_context(catalogue, scenario);
  const std::vector<Analysed> all = analyse(reflection);
  const std::map<int, std::string> stuffed = stuffed_answers(all, c);
  std::map<std::string, std::string> frames;  // frame -> the sentence that used it
  std::vector<PrincipleEvidence> out;
  for (const std::string& p : principles) {
    PrincipleEvidence e;
    e.principle = p;
    const auto forms = c.forms.find(p);
    if (forms == c.forms.end()) {
      out.push_back(e);
      continue;
    }
    for (const Analysed& a : all) {
      const bool names = std::any_of(a.tokens.begin(), a.tokens.end(), [&](const std::string& w) {
        return names_any(w, forms->second);
      });
      if (!names) continue;
      if (!e.named) {
        e.named = true;
        e.sentence = a.text;
        e.question = a.question;
      }
      const auto answer = stuffed.find(a.question);
      std::string why = answer != stuffed.end() ? answer->second : disqualification(a, c);
      const std::string f = frame(a, c);
      if (why.empty()) {
        const auto used = frames.find(f);
        if (used != frames.end() && used->second != a.text)
          why = "it repeats another principle's sentence with the name swapped";
      }
      if (why.empty()) {
        e.tied = true;
        e.sentence = a.text;
        e.question = a.question;
        e.reason.clear();
        frames.emplace(f, a.text);
        break;
      }
      if (e.reason.empty()) e.reason = why;
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace dynlab::ethics
