// URDF import: the tree a URDF describes, cut to the serial chain base_link..tip_link, with fixed
// joints merged, as dynlab's Convention::general links (A = pre * motion(q) * post).
//
// Conventions (see robot_file.hpp for the API):
// - A moving joint with unit axis a becomes pre = pending * origin * Ra, motion about/along z,
//   post = Ra^T, where Ra * z = a. So the frame after post is exactly the URDF child link's frame
//   and its <inertial> data are used as written. Ra is the smallest rotation taking z to a when
//   a.z >= 0 (Rodrigues), and that of -a followed by Rx(pi) when a.z < 0: exact for axis-aligned
//   axes (Ra = I for z), never near its singularity.
// - Fixed joints before the first moving joint form the robot's base (the links they carry are on
//   the ground: their masses are dropped). A fixed joint after a moving link folds its transform
//   into the next moving joint's pre, and its child's inertial into that moving link (mass, COM,
//   tensor by the parallel-axis theorem, in the moving link's frame). The fixed transforms after
//   the last moving joint become the robot's tool.
// - Default base: the tree's root. Default tip: the end of the longest path from the base,
//   counting moving joints first and then all joints; ties go to the first in document order.
// - Links off the chain are left out, as KDL's Tree::getChain does.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>

#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/xml.hpp"
#include "numbers.hpp"

namespace dynlab {

namespace {

enum class UrdfJointType { revolute, continuous, prismatic, fixed, floating, planar };

struct UrdfLink {
  std::string name;
  pugi::xml_node node;
  pugi::xml_node inertial;  ///< empty if the link has none (massless)
  LinkDynamics dyn;         ///< in the link's own frame
  int parent_joint = -1;
  std::vector<int> child_joints;  ///< document order
};

struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::fixed;
  pugi::xml_node node;
  int parent = -1, child = -1;  ///< link indices
  Transform origin;             ///< parent link frame <- joint frame (= child link frame at q = 0)
  Vec3 axis = Vec3::UnitX();    ///< unit, in the joint frame (moving joints only)
  std::optional<JointLimits> limits;
  std::string mimic;  ///< the joint it mimics, empty if none

  bool moves() const {
    return type == UrdfJointType::revolute || type == UrdfJointType::continuous ||
           type == UrdfJointType::prismatic;
  }
};

/// The rotation Ra with Ra * z = axis (axis a unit vector); see the file comment.
Mat3 axis_alignment(const Vec3& axis) {
  if (axis.z() < 0) {
    Mat3 flip = Mat3::Zero();  // Rx(pi), exactly
    flip.diagonal() << 1, -1, -1;
    return axis_alignment(-axis) * flip;
  }
  // Rodrigues for the rotation about z x a taking z to a: I + [v]x + [v]x^2 / (1 + cos).
  const Mat3 K = skew(Vec3(-axis.y(), axis.x(), 0));
  return Mat3::Identity() + K + K * K / (1 + axis.z());
}

/// Parallel-axis composition: adds body c (given in frame F) to body d (in frame L), T = L <- F.
/// Both tensors are about their own COM; the result is about the combined COM, in L's axes.
void merge_inertial(LinkDynamics& d, const LinkDynamics& c, const Transform& T) {
  const double m = d.m + c.m;
  const Vec3 rc = T * c.r;
  const Vec3 r = m > 0 ? Vec3((d.m * d.r + c.m * rc) / m) : d.r;
  const auto shift = [](double mass, const Vec3& offset) -> Mat3 {
    return mass * (offset.squaredNorm() * Mat3::Identity() - offset * offset.transpose());
  };
  const Mat3 I = d.I + shift(d.m, d.r - r) + T.R * c.I * T.R.transpose() + shift(c.m, rc - r);
  d.I = 0.5 * (I + I.transpose());
  d.m = m;
  d.r = r;
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

class UrdfReader {
 public:
  UrdfReader(const std::string& text, std::string origin, const LoadOptions& options)
      : text_(text), origin_(std::move(origin)), options_(options) {}

  LoadedRobot read() {
    pugi::xml_document doc;
    try {
      parse_xml(doc, text_, origin_);
    } catch (const XmlError& e) {
      throw ModelError(e.what());
    }
    const pugi::xml_node root = doc.child("robot");
    if (!root)
      fail(doc.first_child() ? doc.first_child() : doc,
           "the root element must be <robot> (is this a URDF?)");
    read_tree(root);
    const int base = base_link(root);
    const int tip = tip_link(root, base);
    LoadedRobot loaded;
    loaded.robot = chain(root, base, tip);
    for (Diagnostic& d : check_or_throw(loaded.robot, options_.strict))
      warnings_.push_back(std::move(d));
    loaded.warnings = std::move(warnings_);
    return loaded;
  }

 private:
  const std::string& text_;
  std::string origin_;
  const LoadOptions& options_;
  std::vector<UrdfLink> links_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int> link_index_;
  std::set<std::string> joint_names_;
  std::vector<Diagnostic> warnings_;

  SourceLocation where(const pugi::xml_node& node) const {
    const TextPosition p = text_position(text_, node.offset_debug());
    return SourceLocation{origin_, p.line, p.column};
  }

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& message,
                         const std::string& link = "") const {
    throw ModelError(Diagnostic{Severity::error, where(node), link, message});
  }

  // ---- numbers ---------------------------------------------------------------------------------

  /// `what` names the owner in messages ("joint 'elbow'", "link 'forearm'").
  std::vector<double> numbers(const pugi::xml_node& node, const char* attribute, std::size_t count,
                              const std::string& what) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    const auto values = detail::parse_numbers(a.value());
    if (!values)
      fail(node, fmt::format("{}: '{}' of <{}> is not a list of finite numbers: \"{}\"", what,
                             attribute, node.name(), a.value()));
    if (values->size() != count)
      fail(node, fmt::format("{}: '{}' of <{}> needs {} number{}, got {}: \"{}\"", what, attribute,
                             node.name(), count, count == 1 ? "" : "s", values->size(), a.value()));
    return *values;
  }

  double number(const pugi::xml_node& node, const char* attribute, double fallback,
                const std::string& what) const {
    if (!node.attribute(attribute)) return fallback;
    return numbers(node, attribute, 1, what)[0];
  }

  Vec3 vec3(const pugi::xml_node& node, const char* attribute, const Vec3& fallback,
            const std::string& what) const {
    if (!node.attribute(attribute)) return fallback;
    const auto v = numbers(node, attribute, 3, what);
    return {v[0], v[1], v[2]};
  }

  /// <origin xyz rpy>: both optional, default 0; a missing <origin> is the identity.
  Transform pose(const pugi::xml_node& parent, const std::string& what) const {
    const pugi::xml_node n = parent.child("origin");
    if (!n) return Transform::identity();
    return {rpy_to_matrix(vec3(n, "rpy", Vec3::Zero(), what)), vec3(n, "xyz", Vec3::Zero(), what)};
  }

  // ---- the tree --------------------------------------------------------------------------------

  void read_tree(const pugi::xml_node& root) {
    for (const pugi::xml_node& n : root.children("link")) read_link(n);
    if (links_.empty()) fail(root, "<robot> has no <link>");
    for (const pugi::xml_node& n : root.children("joint")) read_joint(n);
    find_cycles();
  }

  void read_link(const pugi::xml_node& node) {
    UrdfLink l;
    l.node = node;
    l.name = node.attribute("name").value();
    if (l.name.empty()) fail(node, "<link> needs a name");
    const std::string what = "link '" + l.name + "'";
    if (link_index_.count(l.name)) fail(node, fmt::format("a second link named '{}'", l.name));
    if (const pugi::xml_node in = node.child("inertial")) {
      l.inertial = in;
      const Transform T = pose(in, what);
      if (const pugi::xml_node mass = in.child("mass")) {
        if (!mass.attribute("value")) fail(mass, what + ": <mass> needs the attribute 'value'");
        l.dyn.m = number(mass, "value", 0, what);
      }
      if (const pugi::xml_node i = in.child("inertia")) {
        const double ixx = number(i, "ixx", 0, what), iyy = number(i, "iyy", 0, what),
                     izz = number(i, "izz", 0, what), ixy = number(i, "ixy", 0, what),
                     ixz = number(i, "ixz", 0, what), iyz = number(i, "iyz", 0, what);
        Mat3 I;  // URDF's matrix is the tensor itself (its ixy is the lecture's -Ixy)
        I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
        const Mat3 rotated = T.R * I * T.R.transpose();  // into the link frame's axes
        l.dyn.I = 0.5 * (rotated + rotated.transpose());
      }
      l.dyn.r = T.p;
    }
    link_index_.emplace(l.name, static_cast<int>(links_.size()));
    links_.push_back(std::move(l));
  }

  int link_named(const pugi::xml_node& joint, const char* role, const std::string& what) const {
    const pugi::xml_node n = joint.child(role);
    if (!n) fail(joint, fmt::format("{} needs a <{} link=\"...\"/>", what, role));
    const std::string name = n.attribute("link").value();
    if (name.empty()) fail(n, fmt::format("{}: <{}> needs the attribute 'link'", what, role));
    const auto it = link_index_.find(name);
    if (it == link_index_.end())
      fail(n, fmt::format("{}: its {} link '{}' does not exist (no <link name=\"{}\">)", what, role,
                          name, name));
    return it->second;
  }

  void read_joint(const pugi::xml_node& node) {
    UrdfJoint j;
    j.node = node;
    j.name = node.attribute("name").value();
    if (j.name.empty()) fail(node, "<joint> needs a name");
    const std::string what = "joint '" + j.name + "'";
    if (!joint_names_.insert(j.name).second)
      fail(node, fmt::format("a second joint named '{}'", j.name));
    const std::string type = node.attribute("type").value();
    if (type == "revolute")
      j.type = UrdfJointType::revolute;
    else if (type == "continuous")
      j.type = UrdfJointType::continuous;
    else if (type == "prismatic")
      j.type = UrdfJointType::prismatic;
    else if (type == "fixed")
      j.type = UrdfJointType::fixed;
    else if (type == "floating")
      j.type = UrdfJointType::floating;
    else if (type == "planar")
      j.type = UrdfJointType::planar;
    else if (type.empty())
      fail(node, what + " needs a type");
    else
      fail(node, fmt::format("{} has the unknown type '{}' (URDF's are revolute, continuous, "
                             "prismatic, fixed, floating, planar)",
                             what, type));
    j.parent = link_named(node, "parent", what);
    j.child = link_named(node, "child", what);
    j.origin = pose(node, what);
    if (j.moves()) {
      // A fixed, floating or planar joint's axis and limits are ignored (fixed ones often carry
      // axis="0 0 0").
      if (const pugi::xml_node a = node.child("axis")) {
        const Vec3 axis = vec3(a, "xyz", Vec3::UnitX(), what);
        if (!(axis.norm() > 1e-12))
          fail(a, fmt::format("{}: its axis \"{}\" has no direction", what,
                              a.attribute("xyz").value()));
        j.axis = axis.normalized();
      }
      const pugi::xml_node lim = node.child("limit");
      if (j.type != UrdfJointType::continuous && lim &&
          (lim.attribute("lower") || lim.attribute("upper")))
        j.limits = JointLimits{number(lim, "lower", 0, what), number(lim, "upper", 0, what)};
      if (const pugi::xml_node m = node.child("mimic")) j.mimic = m.attribute("joint").value();
    }
    const int index = static_cast<int>(joints_.size());
    UrdfLink& child = links_[static_cast<std::size_t>(j.child)];
    if (child.parent_joint >= 0)
      fail(node, fmt::format("{}: link '{}' is already the child of joint '{}'; a URDF is a tree "
                             "(each link has one parent joint)",
                             what, child.name,
                             joints_[static_cast<std::size_t>(child.parent_joint)].name));
    child.parent_joint = index;
    links_[static_cast<std::size_t>(j.parent)].child_joints.push_back(index);
    joints_.push_back(std::move(j));
  }

  const UrdfJoint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  const UrdfLink& link(int i) const { return links_[static_cast<std::size_t>(i)]; }

  /// Each link has at most one parent, so a cycle is a loop of parent pointers.
  void find_cycles() const {
    std::vector<int> state(links_.size(), 0);  // 0 unseen, 1 on the current walk, 2 done
    for (std::size_t start = 0; start < links_.size(); ++start) {
      std::vector<int> walk;
      int l = static_cast<int>(start);
      while (l >= 0 && state[static_cast<std::size_t>(l)] == 0) {
        state[static_cast<std::size_t>(l)] = 1;
        walk.push_back(l);
        const int pj = link(l).parent_joint;
        l = pj < 0 ? -1 : joint(pj).parent;
      }
      if (l >= 0 && state[static_cast<std::size_t>(l)] == 1) {
        // l is on the loop: name it parent to child, starting and ending at l.
        std::vector<std::string> loop{link(l).name};
        int k = l;
        do {
          k = joint(link(k).parent_joint).parent;
          loop.insert(loop.begin(), link(k).name);
        } while (k != l);
        std::string path;
        for (const std::string& name : loop) path += (path.empty() ? "" : " -> ") + name;
        const UrdfJoint& closing = joint(link(l).parent_joint);
        fail(closing.node, fmt::format("joint '{}' closes a cycle of links ({}); a URDF is a tree",
                                       closing.name, path));
      }
      for (int w : walk) state[static_cast<std::size_t>(w)] = 2;
    }
  }

  std::vector<std::string> link_names() const {
    std::vector<std::string> names;
    for (const UrdfLink& l : links_) names.push_back(l.name);
    return names;
  }

  int base_link(const pugi::xml_node& root) const {
    if (!options_.base_link.empty()) {
      const auto it = link_index_.find(options_.base_link);
      if (it == link_index_.end())
        fail(root, fmt::format("unknown base link '{}' (the URDF's links: {})", options_.base_link,
                               list(link_names())));
      return it->second;
    }
    std::vector<std::string> roots;
    int found = -1;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (links_[i].parent_joint >= 0) continue;
      roots.push_back(links_[i].name);
      if (found < 0) found = static_cast<int>(i);
    }
    if (roots.size() > 1)
      fail(root, fmt::format("the URDF has {} root links ({}), a URDF has one; choose the chain's "
                             "base link",
                             roots.size(), list(roots)));
    return found;  // a root exists: find_cycles() ruled out loops
  }

  /// (moving joints, all joints) on the longest path below `from`, and where it ends.
  struct Reach {
    int moving = 0, total = 0, end = -1;
  };
  Reach longest_path(int from) const {
    Reach best{0, 0, from};
    for (int j : link(from).child_joints) {
      Reach r = longest_path(joint(j).child);
      r.total += 1;
      r.moving += joint(j).type == UrdfJointType::fixed ? 0 : 1;
      if (r.moving > best.moving || (r.moving == best.moving && r.total > best.total)) best = r;
    }
    return best;
  }

  int tip_link(const pugi::xml_node& root, int base) const {
    if (options_.tip_link.empty()) return longest_path(base).end;
    const auto it = link_index_.find(options_.tip_link);
    if (it == link_index_.end())
      fail(root, fmt::format("unknown tip link '{}' (the URDF's links: {})", options_.tip_link,
                             list(link_names())));
    return it->second;
  }

  /// The joints from base down to tip.
  std::vector<int> path(int base, int tip) const {
    std::vector<int> joints;
    for (int l = tip; l != base;) {
      const int pj = link(l).parent_joint;
      if (pj < 0)
        fail(link(tip).node, fmt::format("tip link '{}' is not below base link '{}' in the tree",
                                         link(tip).name, link(base).name));
      joints.insert(joints.begin(), pj);
      l = joint(pj).parent;
    }
    return joints;
  }

  // ---- the chain -------------------------------------------------------------------------------

  Robot chain(const pugi::xml_node& root, int base, int tip) {
    Robot r;
    r.name = root.attribute("name").value();
    if (r.name.empty()) r.name = std::filesystem::path(origin_).stem().string();
    r.where = SourceLocation{origin_, 0, 0};
    r.gravity = Vec3(0, 0, 9.81);
    // From the current frame (the base link, then the last moving link) to the current link.
    Transform pending = Transform::identity();
    for (int j : path(base, tip)) {
      const UrdfJoint& J = joint(j);
      const UrdfLink& child = link(J.child);
      if (J.type == UrdfJointType::floating || J.type == UrdfJointType::planar)
        fail(J.node,
             fmt::format(
                 "joint '{}' is {}: dynlab's chains have revolute, continuous, "
                 "prismatic and fixed joints; choose a base link below it (or a tip above it)",
                 J.name, J.type == UrdfJointType::planar ? "planar" : "floating"));
      if (J.type == UrdfJointType::fixed) {
        pending = pending * J.origin;
        if (!r.links.empty()) merge_fixed(r.links.back(), child, pending);
        continue;
      }
      const Transform Ra{axis_alignment(J.axis), Vec3::Zero()};
      Link l;
      l.name = child.name;
      l.type = J.type == UrdfJointType::prismatic ? JointType::prismatic : JointType::revolute;
      l.convention = Convention::general;
      if (r.links.empty()) {
        r.base = pending;
        l.pre = J.origin * Ra;
      } else {
        l.pre = pending * J.origin * Ra;
      }
      l.post = Ra.inverse();
      l.qlim = J.limits;
      l.dyn = child.dyn;
      l.where = where(J.node);
      if (!J.mimic.empty())
        warnings_.push_back(
            {Severity::warning, l.where, l.name,
             fmt::format("joint '{}' mimics joint '{}' in the URDF; dynlab moves it "
                         "as an independent joint",
                         J.name, J.mimic)});
      r.links.push_back(std::move(l));
      pending = Transform::identity();
    }
    if (r.links.empty())
      fail(link(tip).node, fmt::format("no moving joint between base link '{}' and tip link '{}'",
                                       link(base).name, link(tip).name));
    r.tool = pending;
    r.comment = fmt::format("Imported from the URDF {}: the chain {} .. {}, fixed joints merged.",
                            std::filesystem::path(origin_).filename().string(), link(base).name,
                            link(tip).name);
    return r;
  }

  /// Folds a fixed child link (T = moving link frame <- child frame) into the moving link. The
  /// child's own data is checked first, so that a merge cannot hide, e.g., a negative mass.
  void merge_fixed(Link& into, const UrdfLink& child, const Transform& T) {
    if (!child.inertial) return;
    Robot alone;
    Link as_link;
    as_link.name = child.name;
    as_link.convention = Convention::general;
    as_link.dyn = child.dyn;
    as_link.where = where(child.inertial);
    alone.links.push_back(as_link);
    for (Diagnostic& d : check_or_throw(alone, options_.strict)) {
      d.message += fmt::format(" (merged into link '{}')", into.name);
      warnings_.push_back(std::move(d));
    }
    merge_inertial(into.dyn, child.dyn, T);
  }
};

}  // namespace

LoadedRobot parse_urdf(const std::string& text, const std::string& origin,
                       const LoadOptions& options) {
  return UrdfReader(text, origin, options).read();
}

LoadedRobot load_urdf(const std::string& path, const LoadOptions& options) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw ModelError(path + ": error: " + e.what());
  }
  return parse_urdf(text, path, options);
}

}  // namespace dynlab
