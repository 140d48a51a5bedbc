// dynlab's XML robot format: reading with file:line:column diagnostics, and exact writing.
// The format is documented in lib/models/README.md.
#include <fmt/format.h>

#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/xml.hpp"
#include "numbers.hpp"

namespace dynlab {

namespace {

class XmlReader {
 public:
  XmlReader(const std::string& text, std::string origin) : text_(text), origin_(std::move(origin)) {}

  Robot read() {
    pugi::xml_document doc;
    try {
      parse_xml(doc, text_, origin_);
    } catch (const XmlError& e) {
      throw ModelError(e.what());
    }
    const pugi::xml_node root = doc.child("robot");
    if (!root) fail(doc.first_child() ? doc.first_child() : doc, "the root element must be <robot>");
    return robot(root);
  }

 private:
  const std::string& text_;
  std::string origin_;

  SourceLocation where(const pugi::xml_node& node) const {
    const TextPosition p = text_position(text_, node.offset_debug());
    return SourceLocation{origin_, p.line, p.column};
  }

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& message,
                         const std::string& link = "") const {
    throw ModelError(Diagnostic{Severity::error, where(node), link, message});
  }

  /// Refuses an attribute or child element not named, and a second child of a name not in
  /// `repeatable` (a second <dh> would otherwise be ignored silently).
  void allow(const pugi::xml_node& node, std::initializer_list<const char*> attributes,
             std::initializer_list<const char*> children,
             std::initializer_list<const char*> repeatable = {}) const {
    for (const pugi::xml_attribute& a : node.attributes()) {
      bool known = false;
      for (const char* name : attributes) known = known || std::string(a.name()) == name;
      if (!known)
        fail(node, fmt::format("unknown attribute '{}' on <{}>", a.name(), node.name()));
    }
    std::set<std::string> seen;
    for (const pugi::xml_node& c : node.children()) {
      if (c.type() != pugi::node_element) continue;
      bool known = false, repeats = false;
      for (const char* name : children) known = known || std::string(c.name()) == name;
      for (const char* name : repeatable) repeats = repeats || std::string(c.name()) == name;
      if (!known) fail(c, fmt::format("unknown element <{}> in <{}>", c.name(), node.name()));
      if (!seen.insert(c.name()).second && !repeats)
        fail(c, fmt::format("a second <{}> in <{}> (give it once)", c.name(), node.name()));
    }
  }

  /// format="dynlab-robot" and version="1" where given: a newer file is refused, not half-read.
  void check_format(const pugi::xml_node& root) const {
    const pugi::xml_attribute format = root.attribute("format"), version = root.attribute("version");
    if (format && std::string(format.value()) != "dynlab-robot")
      fail(root, fmt::format("format=\"{}\": this reader reads format=\"dynlab-robot\"", format.value()));
    if (version && std::string(version.value()) != "1")
      fail(root, fmt::format("version=\"{}\": this reader reads version 1 of the dynlab robot format", version.value()));
  }

  std::vector<double> numbers(const pugi::xml_node& node, const char* attribute,
                              std::size_t count) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a) fail(node, fmt::format("<{}> needs the attribute '{}'", node.name(), attribute));
    const auto values = detail::parse_numbers(a.value());
    if (!values)
      fail(node, fmt::format("'{}' of <{}> is not a list of finite numbers: \"{}\"", attribute,
                             node.name(), a.value()));
    if (count != 0 && values->size() != count)
      fail(node, fmt::format("'{}' of <{}> needs {} numbers, got {}", attribute, node.name(), count,
                             values->size()));
    return *values;
  }

  double number(const pugi::xml_node& node, const char* attribute, double fallback) const {
    if (!node.attribute(attribute)) return fallback;
    return numbers(node, attribute, 1)[0];
  }

  Vec3 vec3(const pugi::xml_node& node, const char* attribute, const Vec3& fallback) const {
    if (!node.attribute(attribute)) return fallback;
    const auto v = numbers(node, attribute, 3);
    return {v[0], v[1], v[2]};
  }

  /// <base>, <tool>, <pre>, <post>: xyz + rpy, or a 3x4 / 4x4 row-major matrix.
  Transform pose(const pugi::xml_node& node) const {
    allow(node, {"xyz", "rpy", "matrix"}, {});
    if (node.attribute("matrix")) {
      if (node.attribute("xyz") || node.attribute("rpy"))
        fail(node, fmt::format("<{}> takes either matrix or xyz/rpy, not both", node.name()));
      const auto v = numbers(node, "matrix", 0);
      if (v.size() != 12 && v.size() != 16)
        fail(node, fmt::format("'matrix' of <{}> needs 12 (3x4) or 16 (4x4) numbers, got {}",
                               node.name(), v.size()));
      if (v.size() == 16 && (v[12] != 0 || v[13] != 0 || v[14] != 0 || v[15] != 1))
        fail(node, fmt::format("the last row of <{}>'s matrix must be 0 0 0 1", node.name()));
      Transform T;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) T.R(i, j) = v[static_cast<std::size_t>(4 * i + j)];
        T.p(i) = v[static_cast<std::size_t>(4 * i + 3)];
      }
      return T;
    }
    return {rpy_to_matrix(vec3(node, "rpy", Vec3::Zero())), vec3(node, "xyz", Vec3::Zero())};
  }

  /// A `title`: plain text of one line that every room can print as it stands (the robot's
  /// display name, or a configuration's words).
  /// `what` names it in the message: "the robot's display name", "the pose in words".
  std::string title(const pugi::xml_node& node, std::string_view what) const {
    const std::string t = node.attribute("title").value();
    if (t.empty()) fail(node, fmt::format("title=\"\": give {}, or leave title out", what));
    if (t.front() == ' ' || t.back() == ' ')
      fail(node, fmt::format("title=\"{}\" starts or ends with a space", t));
    if (t.size() > max_title_bytes)
      fail(node, fmt::format("title=\"{}\" is longer than {} bytes", t, max_title_bytes));
    for (char c : t) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        fail(node, "title holds a control character: a title is one line of printable text");
      if (c == '<' || c == '>' || c == '&')
        fail(node, fmt::format("title=\"{}\" holds '{}': a title is plain text, not markup", t, c));
    }
    return t;
  }
  static constexpr std::size_t max_title_bytes = 60;

  Robot robot(const pugi::xml_node& root) {
    allow(root, {"name", "title", "manufacturer", "format", "version"},
          {"comment", "base", "tool", "gravity", "link", "configuration"}, {"link", "configuration"});
    check_format(root);
    Robot r;
    r.where = SourceLocation{origin_, 0, 0};
    r.name = root.attribute("name").value();
    if (r.name.empty()) fail(root, "<robot> needs a name");
    if (root.attribute("title")) r.title = title(root, "the robot's display name");
    r.manufacturer = root.attribute("manufacturer").value();
    r.comment = root.child_value("comment");
    if (auto n = root.child("base")) r.base = pose(n);
    if (auto n = root.child("tool")) r.tool = pose(n);
    if (auto n = root.child("gravity")) {
      allow(n, {"xyz"}, {});
      r.gravity = vec3(n, "xyz", r.gravity);
    }
    std::set<std::string> names;
    for (const pugi::xml_node& n : root.children("link")) {
      r.links.push_back(link(n));
      if (!names.insert(r.links.back().name).second)
        fail(n, fmt::format("a second link named '{}'", r.links.back().name));
    }
    if (r.links.empty()) fail(root, "<robot> has no <link>");
    for (const pugi::xml_node& n : root.children("configuration")) {
      allow(n, {"name", "q", "title"}, {});
      NamedConfiguration c;
      c.name = n.attribute("name").value();
      if (c.name.empty()) fail(n, "<configuration> needs a name");
      if (n.attribute("title")) c.title = title(n, "the pose in words");
      const auto q = numbers(n, "q", static_cast<std::size_t>(r.n()));
      c.q = Eigen::Map<const VecX>(q.data(), static_cast<Eigen::Index>(q.size()));
      r.configurations.push_back(std::move(c));
    }
    return r;
  }

  Link link(const pugi::xml_node& node) {
    allow(node, {"name", "joint", "offset"}, {"dh", "pre", "post", "limits", "dynamics"});
    Link l;
    l.where = where(node);
    l.name = node.attribute("name").value();
    if (l.name.empty()) fail(node, "<link> needs a name");
    const std::string joint = node.attribute("joint").value();
    if (joint == "revolute") l.type = JointType::revolute;
    else if (joint == "prismatic") l.type = JointType::prismatic;
    else fail(node, "joint must be \"revolute\" or \"prismatic\", got \"" + joint + "\"", l.name);
    l.offset = number(node, "offset", 0);

    const pugi::xml_node dh = node.child("dh");
    if (dh) {
      allow(dh, {"convention", "theta", "d", "a", "alpha"}, {});
      const std::string convention = dh.attribute("convention").value();
      if (convention == "standard") l.convention = Convention::standard_dh;
      else if (convention == "modified") l.convention = Convention::modified_dh;
      else fail(dh, "convention must be \"standard\" or \"modified\"", l.name);
      // All four are required: a missing one read as 0 would be a different robot, silently.
      l.dh = {numbers(dh, "theta", 1)[0], numbers(dh, "d", 1)[0], numbers(dh, "a", 1)[0],
              numbers(dh, "alpha", 1)[0]};
      if (node.child("pre") || node.child("post"))
        fail(node, "a link takes <dh> or <pre>/<post>, not both", l.name);
    } else if (node.child("pre") || node.child("post")) {
      l.convention = Convention::general;
      if (auto n = node.child("pre")) l.pre = pose(n);
      if (auto n = node.child("post")) l.post = pose(n);
    } else {
      fail(node, "the link's kinematics is missing: give <dh> or <pre>/<post>", l.name);
    }
    if (auto n = node.child("limits")) {
      allow(n, {"lower", "upper"}, {});
      l.qlim = JointLimits{numbers(n, "lower", 1)[0], numbers(n, "upper", 1)[0]};
    }
    if (auto n = node.child("dynamics")) l.dyn = dynamics(n);
    return l;
  }

  LinkDynamics dynamics(const pugi::xml_node& node) {
    allow(node, {"m", "r", "Jm", "B", "Tc", "G"}, {"inertia"});
    LinkDynamics d;
    d.m = number(node, "m", 0);
    d.r = vec3(node, "r", Vec3::Zero());
    d.Jm = number(node, "Jm", 0);
    d.B = number(node, "B", 0);
    if (node.attribute("Tc")) {
      const auto tc = numbers(node, "Tc", 2);
      d.Tc_pos = tc[0];
      d.Tc_neg = tc[1];
    }
    d.G = number(node, "G", 0);
    if (auto n = node.child("inertia")) {
      allow(n, {"Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Ixz"}, {});
      const double Ixx = number(n, "Ixx", 0), Iyy = number(n, "Iyy", 0), Izz = number(n, "Izz", 0);
      const double Ixy = number(n, "Ixy", 0), Iyz = number(n, "Iyz", 0), Ixz = number(n, "Ixz", 0);
      // The lecture's tensor: products of inertia enter with a minus sign.
      d.I << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
    }
    return d;
  }
};

// ---- writing ----------------------------------------------------------------------------------

std::string num(double v) { return fmt::format("{}", v); }

std::string nums(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + num(v);
  return s;
}

void write_pose(pugi::xml_node parent, const char* name, const Transform& T, bool skip_identity) {
  const bool identity_rotation = T.R == Mat3::Identity();
  if (skip_identity && identity_rotation && T.p.isZero(0)) return;
  pugi::xml_node n = parent.append_child(name);
  if (identity_rotation) {
    n.append_attribute("xyz") = nums({T.p.x(), T.p.y(), T.p.z()}).c_str();
    return;
  }
  std::string m;
  for (int i = 0; i < 3; ++i)
    m += (i ? "  " : "") + nums({T.R(i, 0), T.R(i, 1), T.R(i, 2), T.p(i)});
  n.append_attribute("matrix") = m.c_str();
}

}  // namespace

LoadedRobot parse_robot_xml(const std::string& text, const std::string& origin,
                            const LoadOptions& options) {
  XmlReader reader(text, origin);
  LoadedRobot loaded{reader.read(), {}};
  loaded.warnings = check_or_throw(loaded.robot, options.strict);
  return loaded;
}

LoadedRobot load_robot_xml(const std::string& path, const LoadOptions& options) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw ModelError(path + ": error: " + e.what());
  }
  return parse_robot_xml(text, path, options);
}

std::string robot_to_xml(const Robot& robot) {
  pugi::xml_document doc;
  pugi::xml_node root = doc.append_child("robot");
  root.append_attribute("name") = robot.name.c_str();
  if (!robot.title.empty()) root.append_attribute("title") = robot.title.c_str();
  if (!robot.manufacturer.empty()) root.append_attribute("manufacturer") = robot.manufacturer.c_str();
  root.append_attribute("format") = "dynlab-robot";
  root.append_attribute("version") = "1";
  if (!robot.comment.empty())
    root.append_child("comment").append_child(pugi::node_pcdata).set_value(robot.comment.c_str());
  write_pose(root, "base", robot.base, true);
  write_pose(root, "tool", robot.tool, true);
  root.append_child("gravity").append_attribute("xyz") =
      nums({robot.gravity.x(), robot.gravity.y(), robot.gravity.z()}).c_str();
  for (const Link& l : robot.links) {
    pugi::xml_node n = root.append_child("link");
    n.append_attribute("name") = l.name.c_str();
    n.append_attribute("joint") = to_string(l.type);
    if (l.offset != 0) n.append_attribute("offset") = num(l.offset).c_str();
    if (l.convention == Convention::general) {
      write_pose(n, "pre", l.pre, false);
      write_pose(n, "post", l.post, false);
    } else {
      pugi::xml_node dh = n.append_child("dh");
      dh.append_attribute("convention") = to_string(l.convention);
      dh.append_attribute("theta") = num(l.dh.theta).c_str();
      dh.append_attribute("d") = num(l.dh.d).c_str();
      dh.append_attribute("a") = num(l.dh.a).c_str();
      dh.append_attribute("alpha") = num(l.dh.alpha).c_str();
    }
    if (l.qlim) {
      pugi::xml_node lim = n.append_child("limits");
      lim.append_attribute("lower") = num(l.qlim->lower).c_str();
      lim.append_attribute("upper") = num(l.qlim->upper).c_str();
    }
    const LinkDynamics& d = l.dyn;
    pugi::xml_node dyn = n.append_child("dynamics");
    dyn.append_attribute("m") = num(d.m).c_str();
    dyn.append_attribute("r") = nums({d.r.x(), d.r.y(), d.r.z()}).c_str();
    dyn.append_attribute("Jm") = num(d.Jm).c_str();
    dyn.append_attribute("B") = num(d.B).c_str();
    dyn.append_attribute("Tc") = nums({d.Tc_pos, d.Tc_neg}).c_str();
    dyn.append_attribute("G") = num(d.G).c_str();
    pugi::xml_node in = dyn.append_child("inertia");
    in.append_attribute("Ixx") = num(d.I(0, 0)).c_str();
    in.append_attribute("Iyy") = num(d.I(1, 1)).c_str();
    in.append_attribute("Izz") = num(d.I(2, 2)).c_str();
    in.append_attribute("Ixy") = num(-d.I(0, 1)).c_str();
    in.append_attribute("Iyz") = num(-d.I(1, 2)).c_str();
    in.append_attribute("Ixz") = num(-d.I(0, 2)).c_str();
  }
  for (const NamedConfiguration& c : robot.configurations) {
    pugi::xml_node n = root.append_child("configuration");
    n.append_attribute("name") = c.name.c_str();
    std::string q;
    for (Eigen::Index i = 0; i < c.q.size(); ++i) q += (i ? " " : "") + num(c.q(i));
    n.append_attribute("q") = q.c_str();
    if (!c.title.empty()) n.append_attribute("title") = c.title.c_str();
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

void save_robot_xml(const Robot& robot, const std::string& path) {
  write_file_atomically(path, robot_to_xml(robot));
}

}  // namespace dynlab
