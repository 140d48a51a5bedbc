#include "dynlab/ethics/data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "dynlab/ethics/text.hpp"
#include "xml_support.hpp"

namespace dynlab::ethics {

using detail::XmlFile;

namespace {

/// Reads the <entries> list of <entry id title>description</entry> elements; ids unique. With
/// `with_forms`, each has forms="..." (the words that name it); `forms_name_id` requires the id
/// among them (a principle is named by its own word; a theme such as continuous-evaluation is not).
std::vector<Entry> read_entries(const XmlFile& f, const pugi::xml_node& root, const char* list,
                                const char* item, bool with_forms, bool forms_name_id = true) {
  const pugi::xml_node parent = f.child(root, list);
  f.only(parent, {item},
         with_forms || std::string(list) != "company-principles"
             ? std::vector<std::string>{}
             : std::vector<std::string>{"source"});
  std::vector<Entry> out;
  std::set<std::string> seen;
  for (const pugi::xml_node& n : parent.children(item)) {
    f.only(n, {},
           with_forms ? std::vector<std::string>{"id", "title", "forms"}
                      : std::vector<std::string>{"id", "title"});
    Entry e;
    e.id = f.attribute(n, "id");
    e.title = f.attribute(n, "title");
    e.description = f.text(n);
    if (with_forms) {
      for (const std::string& w : split_list(f.attribute(n, "forms"), ' '))
        e.forms.push_back(lower(w));
      if (forms_name_id && std::find(e.forms.begin(), e.forms.end(), e.id) == e.forms.end())
        f.fail(n, fmt::format("forms=\"...\" of '{}' must include the name itself", e.id));
    }
    if (!seen.insert(e.id).second) f.fail(n, fmt::format("a second <{}> with id '{}'", item, e.id));
    out.push_back(std::move(e));
  }
  if (out.empty()) f.fail(parent, fmt::format("<{}> lists no <{}>", list, item));
  return out;
}

}  // namespace

const Entry* Vocabulary::find(const std::vector<Entry>& entries, const std::string& id) {
  for (const Entry& e : entries)
    if (e.id == id) return &e;
  return nullptr;
}

const Entry& Vocabulary::principle(const std::string& id) const {
  if (const Entry* e = find(principles, id)) return *e;
  throw std::out_of_range("no principle '" + id + "'");
}

namespace {

Vocabulary read_vocabulary(const XmlFile& f) {
  const pugi::xml_node root = f.root("vocabulary", "dynlab-ethics-vocabulary");
  f.only(root, {"impact-areas", "principles", "dilemmas", "themes", "clause-words", "consequence-words", "function-words",
                "company-principles"},
         {"format", "version"});
  Vocabulary v;
  v.areas = read_entries(f, root, "impact-areas", "area", false);
  v.principles = read_entries(f, root, "principles", "principle", true);
  v.dilemmas = read_entries(f, root, "dilemmas", "dilemma", false);
  v.themes = read_entries(f, root, "themes", "theme", true, false);
  v.company_principles = read_entries(f, root, "company-principles", "company-principle", false);
  v.company_source = f.attribute_or(root.child("company-principles"), "source", "");
  const pugi::xml_node clause = root.child("clause-words");
  if (!clause) f.fail(root, "no <clause-words>: the grader needs them to tell a sentence from a list of words");
  for (const std::string& w : split_list(f.text(clause), ' '))
    if (!w.empty()) v.clause_words.insert(lower(w));
  if (v.clause_words.empty()) f.fail(clause, "<clause-words> is empty");
  const pugi::xml_node consequence = root.child("consequence-words");
  if (!consequence)
    f.fail(root, "no <consequence-words>: the grader needs them to tell an applied principle from a list");
  for (const std::string& w : split_list(f.text(consequence), ' '))
    if (!w.empty()) v.consequence_words.insert(lower(w));
  if (v.consequence_words.empty()) f.fail(consequence, "<consequence-words> is empty");
  const pugi::xml_node function = root.child("function-words");
  if (!function) f.fail(root, "no <function-words>: the grader needs them to tell prose from a list of nouns");
  for (const std::string& w : split_list(f.text(function), ' '))
    if (!w.empty()) v.function_words.insert(lower(w));
  if (v.function_words.empty()) f.fail(function, "<function-words> is empty");
  return v;
}

ForceThresholds read_force_thresholds(const XmlFile& f) {
  const pugi::xml_node root = f.root("force-thresholds", "dynlab-force-thresholds");
  f.only(root, {"source", "caveat", "region"},
         {"format", "version", "unit", "pressure-unit", "contact", "transient-factor"});
  if (f.attribute(root, "unit") != "N") f.fail(root, "unit=\"...\" must be \"N\"");
  if (f.attribute(root, "pressure-unit") != "N/cm2")
    f.fail(root, "pressure-unit=\"...\" must be \"N/cm2\"");
  ForceThresholds t;
  t.contact = f.attribute(root, "contact");
  t.transient_factor = f.number(root, "transient-factor");
  if (!(t.transient_factor >= 1))
    f.fail(root, fmt::format("transient-factor=\"{}\" must be at least 1", t.transient_factor));
  t.source = f.text(f.child(root, "source"));
  t.caveat = f.text(f.child(root, "caveat"));
  std::set<std::string> seen;
  for (const pugi::xml_node& n : root.children("region")) {
    f.only(n, {}, {"id", "title", "force", "pressure", "transient", "status"});
    ForceThreshold r;
    r.id = f.attribute(n, "id");
    r.title = f.attribute(n, "title");
    r.status = f.attribute(n, "status");
    r.force = f.number(n, "force");
    if (r.force <= 0) f.fail(n, fmt::format("force=\"{}\" must be positive", r.force));
    r.pressure = f.number(n, "pressure");
    if (r.pressure <= 0) f.fail(n, fmt::format("pressure=\"{}\" must be positive", r.pressure));
    const std::string transient = f.attribute_or(n, "transient", "allowed");
    if (transient != "allowed" && transient != "not-allowed")
      f.fail(n, fmt::format("transient=\"{}\": use allowed or not-allowed", transient));
    r.transient_allowed = transient == "allowed";
    if (r.status.find("verify") == std::string::npos)
      f.fail(n, "status=\"...\" must say \"verify\": no value here was checked against the standard");
    if (!seen.insert(r.id).second) f.fail(n, fmt::format("a second region '{}'", r.id));
    t.regions.push_back(std::move(r));
  }
  if (t.regions.empty()) f.fail(root, "no <region> thresholds");
  return t;
}

TorqueLimits read_torque_limits(const XmlFile& f) {
  const pugi::xml_node root = f.root("torque-limits", "dynlab-torque-limits");
  f.only(root, {"robot"}, {"format", "version", "unit"});
  TorqueLimits t;
  std::set<std::string> seen;
  for (const pugi::xml_node& r : root.children("robot")) {
    f.only(r, {"source", "joint"}, {"model", "basis"});
    TorqueLimitSet set;
    set.model = f.attribute(r, "model");
    set.basis = f.attribute(r, "basis");
    set.source = f.text(f.child(r, "source"));
    std::vector<double> values;
    for (const pugi::xml_node& j : r.children("joint")) {
      f.only(j, {}, {"index", "max"});
      const double index = f.number(j, "index");
      if (index != static_cast<double>(values.size() + 1))
        f.fail(j,
               fmt::format("joint index {} out of order: expected {}", index, values.size() + 1));
      const double m = f.number(j, "max");
      if (m <= 0) f.fail(j, fmt::format("max=\"{}\" must be positive", m));
      values.push_back(m);
    }
    if (values.empty()) f.fail(r, "no <joint> limits");
    set.tau_max = Eigen::Map<const VecX>(values.data(), static_cast<Eigen::Index>(values.size()));
    if (!seen.insert(set.model).second) f.fail(r, fmt::format("a second set for '{}'", set.model));
    t.robots.push_back(std::move(set));
  }
  return t;
}

Rubric read_rubric(const XmlFile& f) {
  const pugi::xml_node root = f.root("rubric", "dynlab-ethics-rubric");
  f.only(root, {"source", "automatic", "criterion"}, {"format", "version", "id"});
  Rubric r;
  r.id = f.attribute(root, "id");
  r.source = f.text(f.child(root, "source"));
  const pugi::xml_node automatic = f.child(root, "automatic");
  f.only(automatic, {"check"}, {});
  static const std::map<std::string, std::vector<std::string>> known = {
      {"answered", {}},
      {"length", {"min-words", "min-function-share"}},
      {"principles", {"min-sentence-words", "max-keyword-share", "max-principle-share"}},
      {"safety", {"tolerance"}}};
  for (const pugi::xml_node& c : automatic.children("check")) {
    AutomaticCheck check;
    check.id = f.attribute(c, "id");
    const auto k = known.find(check.id);
    if (k == known.end())
      f.fail(c, fmt::format("unknown automatic check '{}' (known: answered, length, principles, "
                            "safety)",
                            check.id));
    std::vector<std::string> attributes = {"id", "points"};
    attributes.insert(attributes.end(), k->second.begin(), k->second.end());
    f.only(c, {}, attributes);
    check.points = f.number(c, "points");
    if (check.points < 0) f.fail(c, "points must not be negative");
    for (const std::string& p : k->second)
      if (c.attribute(p.c_str())) check.parameters[p] = f.number(c, p.c_str());
    check.description = f.text(c);
    if (r.check(check.id)) f.fail(c, fmt::format("a second check '{}'", check.id));
    r.automatic.push_back(std::move(check));
  }
  for (const pugi::xml_node& c : root.children("criterion")) {
    f.only(c, {"level"}, {"id", "title"});
    RubricCriterion criterion;
    criterion.id = f.attribute(c, "id");
    criterion.title = f.attribute(c, "title");
    for (const pugi::xml_node& l : c.children("level")) {
      f.only(l, {}, {"points", "name"});
      RubricLevel level;
      level.points = static_cast<int>(f.number(l, "points"));
      level.name = f.attribute(l, "name");
      level.descriptor = f.text(l);
      if (!criterion.levels.empty() && level.points >= criterion.levels.back().points)
        f.fail(l, "levels must be listed from the most points to the fewest");
      criterion.levels.push_back(std::move(level));
    }
    if (criterion.levels.size() < 2) f.fail(c, "a criterion needs at least two levels");
    r.criteria.push_back(std::move(criterion));
  }
  if (r.criteria.empty()) f.fail(root, "no <criterion> for manual grading");
  return r;
}

}  // namespace

Vocabulary parse_vocabulary(const std::string& text, const std::string& origin) {
  return read_vocabulary(XmlFile(text, origin));
}
Vocabulary load_vocabulary(const std::string& path) {
  return read_vocabulary(XmlFile::load(path));
}

const ForceThreshold* ForceThresholds::find(const std::string& id) const {
  for (const ForceThreshold& r : regions)
    if (r.id == id) return &r;
  return nullptr;
}
ForceThresholds parse_force_thresholds(const std::string& text, const std::string& origin) {
  return read_force_thresholds(XmlFile(text, origin));
}
ForceThresholds load_force_thresholds(const std::string& path) {
  return read_force_thresholds(XmlFile::load(path));
}

const TorqueLimitSet* TorqueLimits::find(const std::string& model) const {
  for (const TorqueLimitSet& r : robots)
    if (r.model == model) return &r;
  return nullptr;
}
TorqueLimits parse_torque_limits(const std::string& text, const std::string& origin) {
  return read_torque_limits(XmlFile(text, origin));
}
TorqueLimits load_torque_limits(const std::string& path) {
  return read_torque_limits(XmlFile::load(path));
}

int RubricCriterion::max_points() const {
  return levels.empty() ? 0 : levels.front().points;
}

const AutomaticCheck* Rubric::check(const std::string& check_id) const {
  for (const AutomaticCheck& c : automatic)
    if (c.id == check_id) return &c;
  return nullptr;
}
double Rubric::parameter(const std::string& check_id, const std::string& key,
                         double fallback) const {
  const AutomaticCheck* c = check(check_id);
  if (!c) return fallback;
  const auto p = c->parameters.find(key);
  return p == c->parameters.end() ? fallback : p->second;
}
double Rubric::automatic_max() const {
  double total = 0;
  for (const AutomaticCheck& c : automatic) total += c.points;
  return total;
}
int Rubric::manual_max() const {
  int total = 0;
  for (const RubricCriterion& c : criteria) total += c.max_points();
  return total;
}
Rubric parse_rubric(const std::string& text, const std::string& origin) {
  return read_rubric(XmlFile(text, origin));
}
Rubric load_rubric(const std::string& path) {
  return read_rubric(XmlFile::load(path));
}

}  // namespace dynlab::ethics
