#include "dynlab/ethics/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "dynlab/ethics/text.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/numbers.hpp"
#include "xml_support.hpp"

namespace dynlab::ethics {

using detail::XmlFile;

namespace {

std::string ids_of(const std::vector<Entry>& entries) {
  std::string s;
  for (const Entry& e : entries) s += (s.empty() ? "" : ", ") + e.id;
  return s;
}

/// <list><item ref="..." [required]>note</item>...</list>, every ref known to the vocabulary.
std::vector<Reference> read_references(const XmlFile& f, const pugi::xml_node& parent,
                                       const char* item, const char* ref_attribute,
                                       const std::vector<Entry>& known, const char* what,
                                       bool may_require) {
  std::vector<Reference> out;
  f.only(parent, {item}, {});
  std::set<std::string> seen;
  for (const pugi::xml_node& n : parent.children(item)) {
    f.only(n, {},
           may_require ? std::vector<std::string>{ref_attribute, "required"}
                       : std::vector<std::string>{ref_attribute});
    Reference r;
    r.id = f.attribute(n, ref_attribute);
    if (!Vocabulary::find(known, r.id))
      f.fail(n, fmt::format("unknown {} '{}' (known: {})", what, r.id, ids_of(known)));
    if (!seen.insert(r.id).second) f.fail(n, fmt::format("{} '{}' listed twice", what, r.id));
    r.note = f.text(n, false);
    if (may_require) {
      const std::string req = f.attribute_or(n, "required", "false");
      if (req != "true" && req != "false")
        f.fail(n, fmt::format("required=\"{}\": use true or false", req));
      r.required = req == "true";
    }
    out.push_back(std::move(r));
  }
  return out;
}

int axis_index(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  return -1;
}

/// "x z" -> the two world axes, or fails.
std::array<int, 2> axis_pair(const XmlFile& f, const pugi::xml_node& n, const char* attribute) {
  const std::string text = f.attribute(n, attribute);
  const auto names = split_list(text, ' ');
  if (names.size() != 2 || axis_index(names[0]) < 0 || axis_index(names[1]) < 0 ||
      names[0] == names[1])
    f.fail(n, fmt::format("{}=\"{}\": expected two different world axes, e.g. \"x z\"", attribute,
                          text));
  return {axis_index(names[0]), axis_index(names[1])};
}

SafetyExercise read_safety(const XmlFile& f, const pugi::xml_node& n) {
  f.only(n, {"direction-name", "note", "contact"},
         {"robot", "q", "direction", "plane", "region", "view"});
  SafetyExercise s;
  s.where = f.location(n);
  s.robot = f.attribute(n, "robot");
  LoadedRobot robot;
  try {
    robot = load_robot(s.robot);
  } catch (const std::exception& e) {
    f.fail(n, fmt::format("robot=\"{}\": {}", s.robot, e.what()));
  }
  s.q_text = f.attribute(n, "q");
  const auto q = parse_number_list(s.q_text);
  if (!q) f.fail(n, fmt::format("q=\"{}\" is not a list of finite numbers", s.q_text));
  if (static_cast<int>(q->size()) != robot.robot.n())
    f.fail(n,
           fmt::format("q has {} values; {} has {} joints", q->size(), s.robot, robot.robot.n()));
  s.q = Eigen::Map<const VecX>(q->data(), static_cast<Eigen::Index>(q->size()));
  const std::string d = f.attribute(n, "direction");
  const auto dv = parse_number_list(d);
  if (!dv || dv->size() != 3)
    f.fail(n, fmt::format("direction=\"{}\": expected three numbers (world x y z)", d));
  s.direction = Vec3((*dv)[0], (*dv)[1], (*dv)[2]);
  if (s.direction.norm() < 1e-12) f.fail(n, "direction must not be the zero vector");
  s.direction.normalize();
  if (n.attribute("plane")) {
    const auto axes = axis_pair(f, n, "plane");
    s.plane = MatX::Zero(3, 2);
    s.plane(axes[0], 0) = 1;
    s.plane(axes[1], 1) = 1;
    s.plane_text = f.attribute(n, "plane");
    const Vec3 in_plane = s.plane * (s.plane.transpose() * s.direction);
    if ((in_plane - s.direction).norm() > 1e-9)
      f.fail(n, "direction must lie in the plane of the strongest-direction search");
  }
  s.region = f.attribute(n, "region");
  if (n.attribute("view")) s.view = axis_pair(f, n, "view");
  s.direction_name = f.text(f.child(n, "direction-name"));
  if (n.child("note")) s.note = f.text(f.child(n, "note"));
  if (n.child("contact")) {
    const pugi::xml_node c = n.child("contact");
    f.only(c, {}, {"area"});
    s.contact_area = f.number(c, "area");
    if (!(s.contact_area > 0))
      f.fail(c, fmt::format("area=\"{}\" (cm²) must be positive", s.contact_area));
    s.contact_name = f.text(c);
  }
  return s;
}

Scenario read_scenario(const XmlFile& f, const Vocabulary& v) {
  const pugi::xml_node root = f.root("scenario", "dynlab-ethics-scenario");
  f.only(root,
         {"title", "summary", "situation", "dilemma", "impacts", "principles", "themes",
          "company-principles", "stakeholders", "terms", "safety-exercise", "questions"},
         {"format", "version", "id"});
  Scenario s;
  s.file = f.origin();
  s.id = f.attribute(root, "id");
  for (char c : s.id)
    if (!(std::islower(static_cast<unsigned char>(c)) ||
          std::isdigit(static_cast<unsigned char>(c)) || c == '-'))
      f.fail(root, fmt::format("id=\"{}\": use lower-case letters, digits and '-'", s.id));
  s.title = f.text(f.child(root, "title"));
  s.summary = f.text(f.child(root, "summary"));
  s.situation = f.text(f.child(root, "situation"));
  for (const pugi::xml_node& d : root.children("dilemma")) {
    f.only(d, {}, {"ref"});
    const std::string id = f.attribute(d, "ref");
    if (!Vocabulary::find(v.dilemmas, id))
      f.fail(d, fmt::format("unknown dilemma '{}' (known: {})", id, ids_of(v.dilemmas)));
    s.dilemmas.push_back(id);
  }
  s.impacts =
      read_references(f, f.child(root, "impacts"), "impact", "area", v.areas, "impact area", false);
  if (s.impacts.empty()) f.fail(root.child("impacts"), "<impacts> lists no <impact area=...>");
  s.principles = read_references(f, f.child(root, "principles"), "principle", "ref", v.principles,
                                 "principle", true);
  if (s.required_principles().empty())
    f.fail(root.child("principles"), "no principle is marked required=\"true\"");
  if (root.child("themes"))
    s.themes =
        read_references(f, f.child(root, "themes"), "theme", "ref", v.themes, "theme", false);
  if (root.child("company-principles"))
    s.company_principles =
        read_references(f, f.child(root, "company-principles"), "company-principle", "ref",
                        v.company_principles, "company principle", false);
  const pugi::xml_node holders = f.child(root, "stakeholders");
  f.only(holders, {"stakeholder"}, {});
  std::set<std::string> seen;
  for (const pugi::xml_node& n : holders.children("stakeholder")) {
    f.only(n, {}, {"id", "name", "terms"});
    Stakeholder h;
    h.id = f.attribute(n, "id");
    h.name = f.attribute(n, "name");
    h.terms = split_list(f.attribute(n, "terms"), ';');
    h.description = f.text(n);
    if (!seen.insert(h.id).second) f.fail(n, fmt::format("stakeholder '{}' listed twice", h.id));
    s.stakeholders.push_back(std::move(h));
  }
  if (s.stakeholders.size() < 2) f.fail(holders, "a scenario needs at least two stakeholders");
  s.terms = split_list(f.text(f.child(root, "terms")), ';');
  if (root.child("safety-exercise")) s.safety = read_safety(f, f.child(root, "safety-exercise"));
  const pugi::xml_node questions = f.child(root, "questions");
  f.only(questions, {"question"}, {});
  for (const pugi::xml_node& q : questions.children("question")) {
    f.only(q, {}, {});
    s.questions.push_back(f.text(q));
  }
  if (s.questions.size() < 2 || s.questions.size() > 4)
    f.fail(questions, fmt::format("{} questions: a scenario has 2 to 4", s.questions.size()));
  return s;
}

}  // namespace

std::vector<std::string> Scenario::required_principles() const {
  std::vector<std::string> out;
  for (const Reference& p : principles)
    if (p.required) out.push_back(p.id);
  return out;
}

std::vector<std::string> Scenario::all_terms() const {
  std::vector<std::string> out;
  const auto add = [&](const std::string& t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (const auto& t : terms) add(t);
  for (const Stakeholder& h : stakeholders)
    for (const auto& t : h.terms) add(t);
  return out;
}

Scenario parse_scenario(const std::string& text, const std::string& origin,
                        const Vocabulary& vocabulary) {
  return read_scenario(XmlFile(text, origin), vocabulary);
}

Scenario load_scenario(const std::string& path, const Vocabulary& vocabulary) {
  return read_scenario(XmlFile::load(path), vocabulary);
}

std::vector<Scenario> load_scenarios(const std::string& dir, const Vocabulary& vocabulary) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DataError(dir + ": error: not a folder of scenarios");
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<Scenario> out;
  for (const auto& p : paths) {
    Scenario s = load_scenario(p, vocabulary);
    for (const Scenario& other : out)
      if (other.id == s.id)
        throw DataError(
            fmt::format("{}: error: scenario id '{}' is also used by {}", p, s.id, other.file));
    out.push_back(std::move(s));
  }
  if (out.empty()) throw DataError(dir + ": error: no scenario files (*.xml)");
  std::sort(out.begin(), out.end(),
            [](const Scenario& a, const Scenario& b) { return a.id < b.id; });
  return out;
}

}  // namespace dynlab::ethics
