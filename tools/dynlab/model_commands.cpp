// dynlab show, fkine, jacob0, jacobe, jtraj.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dynlab/cli/format.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/model/diagnostics.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::calculator {

namespace {

std::string joint_letters(const Robot& r) {
  std::string s;
  for (const Link& l : r.links) s += l.type == JointType::revolute ? 'R' : 'P';
  return s;
}

/// A parameter as the toolbox's displays print it: its shortest form (dynlab's number policy).
std::string g(double v) { return format_number(v, NumberStyle::shortest()); }

/// A parameter as p560.links(j).dyn prints it: 4 significant digits (the lecture's "G = -62.61"
/// of the model's -62.6111, "Bm = 0.00148").
std::string dyn_number(double v) { return format_number(v, NumberStyle::significant(4)); }

std::string link_display(const Link& l, int j) {
  const bool revolute = l.type == JointType::revolute;
  std::string out;
  if (l.convention == Convention::general) {
    out += fmt::format("{}(general): joint {} '{}', offset={}\n", revolute ? "Revolute" : "Prismatic",
                       j, l.name, g(l.offset));
  } else {
    out += fmt::format("{}({}): theta={}, d={}, a={}, alpha={}, offset={}\n",
                       revolute ? "Revolute" : "Prismatic",
                       l.convention == Convention::standard_dh ? "std" : "mod",
                       revolute ? "q" : g(l.dh.theta), revolute ? g(l.dh.d) : "q", g(l.dh.a),
                       g(l.dh.alpha), g(l.offset));
  }
  const LinkDynamics& d = l.dyn;
  out += fmt::format("    m      = {}\n", dyn_number(d.m));
  out += fmt::format("    r      = {:<10} {:<10} {}\n", dyn_number(d.r.x()), dyn_number(d.r.y()), dyn_number(d.r.z()));
  for (int i = 0; i < 3; ++i)
    out += fmt::format("    {} |  {:<10} {:<10} {}\n", i == 0 ? "I      =" : "         ", dyn_number(d.I(i, 0)),
                       dyn_number(d.I(i, 1)), dyn_number(d.I(i, 2)));
  out += fmt::format("    Jm     = {}\n", dyn_number(d.Jm));
  out += fmt::format("    Bm     = {}\n", dyn_number(d.B));
  out += fmt::format("    Tc     = {:<10} (+) {:<10} (-)\n", dyn_number(d.Tc_pos), dyn_number(d.Tc_neg));
  out += fmt::format("    G      = {}\n", dyn_number(d.G));
  if (l.qlim)
    out += fmt::format("    qlim  = {} to {}\n", format_number(l.qlim->lower, NumberStyle::decimals(6)),
                       format_number(l.qlim->upper, NumberStyle::decimals(6)));
  else
    out += "    qlim  = none\n";
  return out;
}

std::string robot_display(const Model& m) {
  const Robot& r = m.robot();
  std::string out = fmt::format("{}{}:: {} axis, {}\n", r.name,
                                r.manufacturer.empty() ? "" : " [" + r.manufacturer + "]", r.n(),
                                joint_letters(r));
  if (!r.comment.empty()) out += "  " + r.comment + "\n";
  const std::string rule = "+---+-----------+-----------+-----------+-----------+-----------+\n";
  out += rule + "| j |     theta |         d |         a |     alpha |    offset |\n" + rule;
  for (int j = 0; j < r.n(); ++j) {
    const Link& l = r.links[static_cast<std::size_t>(j)];
    const bool revolute = l.type == JointType::revolute;
    if (l.convention == Convention::general) {
      out += fmt::format("|{:3d}|{:>11}|{:>11}|{:>11}|{:>11}|{:>11}|\n", j + 1,
                         revolute ? fmt::format("q{}", j + 1) : "(urdf)",
                         revolute ? "(urdf)" : fmt::format("q{}", j + 1), "", "", g(l.offset));
      continue;
    }
    out += fmt::format("|{:3d}|{:>11}|{:>11}|{:>11}|{:>11}|{:>11}|\n", j + 1,
                       revolute ? fmt::format("q{}", j + 1) : g(l.dh.theta),
                       revolute ? g(l.dh.d) : fmt::format("q{}", j + 1), g(l.dh.a), g(l.dh.alpha),
                       g(l.offset));
  }
  out += rule;
  out += fmt::format("grav = {} {} {}   total link mass = {} kg\n", g(r.gravity.x()), g(r.gravity.y()),
                     g(r.gravity.z()), g(m.total_mass()));
  out += "base = \n" + cli::toolbox_matrix(r.base.matrix()) + "tool = \n" + cli::toolbox_matrix(r.tool.matrix());
  std::string names;
  for (const auto& c : r.configurations) names += (names.empty() ? "" : ", ") + c.name;
  out += "named configurations: " + (names.empty() ? std::string("none") : names) + "\n";
  return out;
}

nlohmann::json robot_json(const Model& m) {
  const Robot& r = m.robot();
  nlohmann::json links = nlohmann::json::array();
  for (const Link& l : r.links) {
    const LinkDynamics& d = l.dyn;
    nlohmann::json j = {{"name", l.name}, {"joint", to_string(l.type)},
                        {"convention", to_string(l.convention)}, {"offset", l.offset},
                        {"m", d.m}, {"r", {d.r.x(), d.r.y(), d.r.z()}},
                        {"I", cli::json_rows(d.I)}, {"Jm", d.Jm}, {"B", d.B},
                        {"Tc", {d.Tc_pos, d.Tc_neg}}, {"G", d.G}};
    if (l.convention != Convention::general)
      j["dh"] = {{"theta", l.dh.theta}, {"d", l.dh.d}, {"a", l.dh.a}, {"alpha", l.dh.alpha}};
    if (l.qlim) j["qlim"] = {l.qlim->lower, l.qlim->upper};
    links.push_back(j);
  }
  nlohmann::json configs = nlohmann::json::object();
  for (const auto& c : r.configurations) configs[c.name] = cli::json_vector(c.q);
  return {{"name", r.name}, {"manufacturer", r.manufacturer}, {"n", r.n()},
          {"gravity", {r.gravity.x(), r.gravity.y(), r.gravity.z()}},
          {"base", cli::json_rows(r.base.matrix())}, {"tool", cli::json_rows(r.tool.matrix())},
          {"total_mass", m.total_mass()}, {"links", links}, {"configurations", configs}};
}

}  // namespace

void add_model_commands(Registry& registry) {
  // show
  {
    auto c = std::make_shared<Common>();
    auto link = std::make_shared<int>(0);
    CLI::App* sub = registry.add("show", "print the model as the toolbox displays it (p560, p560.links(j).dyn), and "
                                         "its data warnings on stderr",
                                 *c, [c, link] {
      const Model m = cli::load_model(c->robot);
      if (*link < 0 || *link > m.n())
        throw cli::UsageError(fmt::format("--link {}: {} has links 1..{}", *link, m.robot().name, m.n()));
      // show is where a robot's data is looked at, so its warnings belong here, once the request is
      // known to be valid: a refused one gets its one line of error, not the warning before it
      if (!c->robot.verbose) {
        const LoadedRobot shown{m.robot(), validate(m.robot())};
        if (!shown.warnings.empty()) std::cerr << cli::warning_summary(shown) << "\n";
      }
      if (c->json) {
        nlohmann::json j = robot_json(m);
        if (*link > 0) j = j["links"][static_cast<std::size_t>(*link - 1)];
        std::cout << nlohmann::json{{"command", "show"}, {"robot", m.robot().name}, {"result", j}}.dump() << "\n";
        return 0;
      }
      if (*link > 0) {
        std::cout << link_display(m.robot().links[static_cast<std::size_t>(*link - 1)], *link);
        return 0;
      }
      std::cout << robot_display(m) << "\n";
      for (int j = 1; j <= m.n(); ++j)
        std::cout << "links(" << j << ").dyn\n" << link_display(m.robot().links[static_cast<std::size_t>(j - 1)], j) << "\n";
      return 0;
    });
    sub->add_option("--link", *link, "show only link j (1-based), as p560.links(j).dyn");
  }
  // fkine, jacob0, jacobe
  for (const char* name : {"fkine", "jacob0", "jacobe"}) {
    auto c = std::make_shared<Common>();
    auto q = std::make_shared<std::string>();
    const std::string command = name;
    const std::string help = command == "fkine"   ? "end-effector pose base*A1...An*tool (4x4)"
                             : command == "jacob0" ? "geometric Jacobian in the base frame (6xn, translation rows first)"
                                                   : "geometric Jacobian in the end-effector frame (6xn)";
    CLI::App* sub = registry.add(command, help, *c, [c, q, command] {
      const Model m = cli::load_model(c->robot);
      const VecX qv = cli::joint_vector(m, *q, "--q");
      const MatX result = command == "fkine"    ? MatX(fkine(m, qv).matrix())
                          : command == "jacob0" ? jacob0(m, qv)
                                                : jacobe(m, qv);
      emit(*c, command, m, command == "fkine" ? "T" : "J", result);
      return 0;
    });
    sub->add_option("--q", *q, "joint coordinates: n numbers or a named configuration (default qn, or zeros)");
  }
  // jtraj
  {
    auto c = std::make_shared<Common>();
    struct Args {
      std::string from = "qz", to = "qr", qd0, qd1, time;
      int steps = 10;
      bool all = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* sub = registry.add("jtraj", "quintic joint-space trajectory, as jtraj(q0, q1, N) or jtraj(q0, q1, t)", *c, [c, a] {
      // The count first: nothing is loaded or computed for a run that would not be bounded.
      const bool timed = !a->time.empty();
      const Vec3 t = timed ? Vec3(cli::fixed_vector(a->time, 3, "--time (T0,T1,N)")) : Vec3(0, 1, a->steps);
      const int n = cli::checked_count(t(2), timed ? "--time: N" : "--steps");
      if (!(t(1) > t(0))) throw cli::UsageError("--time: T1 must be greater than T0");
      const Model m = cli::load_model(c->robot);
      const VecX q0 = cli::joint_vector(m, a->from, "--from"), q1 = cli::joint_vector(m, a->to, "--to");
      std::optional<VecX> v0, v1;
      if (!a->qd0.empty()) v0 = cli::joint_vector(m, a->qd0, "--qd0");
      if (!a->qd1.empty()) v1 = cli::joint_vector(m, a->qd1, "--qd1");
      const Trajectory tr = timed ? jtraj(q0, q1, VecX::LinSpaced(n, t(0), t(1)), v0, v1) : jtraj(q0, q1, n, v0, v1);
      if (c->json) {
        std::cout << nlohmann::json{{"command", "jtraj"}, {"robot", m.robot().name},
                                    {"result", cli::json_rows(tr.q)}, {"qd", cli::json_rows(tr.qd)},
                                    {"qdd", cli::json_rows(tr.qdd)}, {"t", cli::json_vector(tr.t)}}
                         .dump()
                  << "\n";
        return 0;
      }
      std::cout << cli::toolbox_assignment("q", tr.q);
      if (a->all) std::cout << cli::toolbox_assignment("qd", tr.qd) << cli::toolbox_assignment("qdd", tr.qdd);
      return 0;
    });
    sub->add_option("--from", a->from, "start configuration (name or numbers)")->capture_default_str();
    sub->add_option("--to", a->to, "end configuration (name or numbers)")->capture_default_str();
    CLI::Option* steps = sub->add_option("--steps", a->steps, fmt::format("number of points in normalised time 0..1 (2 to {})", cli::max_samples))->capture_default_str();
    sub->add_option("--time", a->time, fmt::format("T0,T1,N: N points from T0 to T1 seconds, qd and qdd per second (N from 2 to {})", cli::max_samples))->excludes(steps);
    sub->add_option("--qd0", a->qd0, "initial velocity (default zero)");
    sub->add_option("--qd1", a->qd1, "final velocity (default zero)");
    sub->add_flag("--all", a->all, "also print qd and qdd");
  }
}

}  // namespace dynlab::calculator
