#include "dynlab/ethics/safety.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "dynlab/dynamics/static_force_limits.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "dynlab/util/numbers.hpp"

namespace dynlab::ethics {

namespace {

/// "a, b, c" of a vector in dynlab's one number policy.
std::string numbers(const VecX& v, const NumberStyle& style) { return format_row(v, style, ", "); }

/// The pressure and transient-contact lines of the task: every number from the data or computed.
std::string describe_limits(const Catalogue& catalogue, const SafetyExercise& e,
                            const ForceThreshold& t) {
  const auto n = [](double x) { return format_number(x, NumberStyle::shortest()); };
  std::string s;
  if (e.contact_area > 0) {
    const double pressure_force = t.pressure * e.contact_area;
    s += fmt::format(
        "     Pressure limit {} N/cm² ({}). Over the contact area A = {} cm² ({}) it allows "
        "p·A = {} N, so the lower limit, {} N, governs.\n",
        n(t.pressure), t.status, n(e.contact_area), e.contact_name, n(pressure_force),
        n(std::min(t.force, pressure_force)));
  } else {
    s += fmt::format(
        "     Pressure limit {} N/cm² ({}): for an edge or a corner the contact area is small and "
        "the pressure limit usually governs.\n",
        n(t.pressure), t.status);
  }
  std::string banned;
  for (const ForceThreshold& r : catalogue.thresholds.regions)
    if (!r.transient_allowed) banned += (banned.empty() ? "" : ", ") + lower(r.title);
  if (t.transient_allowed)
    s += fmt::format(
        "     Transient contact (a brief impact the person can recoil from) may reach {} times the "
        "quasi-static values ({}); it is not allowed at all for: {}.\n",
        n(catalogue.thresholds.transient_factor), t.status, banned);
  else
    s += fmt::format(
        "     Transient contact is not allowed for the {} (the regions without it: {}): contact "
        "there is to be designed out, not limited.\n",
        lower(t.title), banned);
  return s;
}

}  // namespace

Model exercise_model(const SafetyExercise& exercise) {
  return Model(load_robot(exercise.robot).robot);
}

SafetyReference solve_safety(const Catalogue& catalogue, const SafetyExercise& exercise) {
  const TorqueLimitSet* limits = catalogue.torque_limits.find(exercise.robot);
  const ForceThreshold* threshold = catalogue.thresholds.find(exercise.region);
  if (!limits || !threshold)
    throw DataError(exercise.where.str() +
                    ": error: no torque limits or threshold for the exercise");
  const Model model = exercise_model(exercise);
  const TorqueBounds bounds = TorqueBounds::symmetric(limits->tau_max);
  SafetyReference r;
  r.tau_max = limits->tau_max;
  r.threshold = *threshold;
  const DirectionalForceLimit along =
      max_static_force(model, exercise.q, bounds, exercise.direction);
  r.lever = along.lever;
  r.force_along = along.force;
  r.limiting_joint = along.limiting_joint + 1;
  const StrongestStaticForce strongest =
      strongest_static_force(model, exercise.q, bounds, exercise.plane);
  r.strongest_bounded = strongest.bounded;
  r.strongest = strongest.force;
  r.strongest_direction = strongest.direction;
  r.pressure_force = exercise.contact_area > 0 ? threshold->pressure * exercise.contact_area : 0;
  r.limit = r.pressure_force > 0 ? std::min(threshold->force, r.pressure_force) : threshold->force;
  r.transient_limit =
      threshold->transient_allowed ? catalogue.thresholds.transient_factor * r.limit : 0;
  r.safe = strongest.bounded && strongest.force <= r.limit && along.force <= r.limit;
  return r;
}

std::string describe_safety(const Catalogue& catalogue, const SafetyExercise& e) {
  const TorqueLimitSet* limits = catalogue.torque_limits.find(e.robot);
  const ForceThreshold* threshold = catalogue.thresholds.find(e.region);
  VecX degrees = e.q * (180.0 / M_PI);
  std::string q_commas;
  for (const auto& piece : split_list(e.q_text, ' '))
    q_commas += (q_commas.empty() ? "" : ",") + piece;
  std::string s;
  s += fmt::format("The {} arm at q = ({}) rad, i.e. ({}) degrees.\n", e.robot,
                   numbers(e.q, NumberStyle::significant(4)), numbers(degrees, NumberStyle::decimals(1)));
  if (limits) {
    s += fmt::format("Joint torque limits |τ| ≤ ({}) N·m ({}).\n", numbers(limits->tau_max, NumberStyle::shortest()),
                     limits->basis);
  }
  s += fmt::format("u = ({}): {}.\n", numbers(e.direction, NumberStyle::shortest()), e.direction_name);
  const std::string where =
      e.plane_text.empty()
          ? std::string("in any direction of space")
          : fmt::format("in any direction of the {}-{} plane", split_list(e.plane_text, ' ')[0],
                        split_list(e.plane_text, ' ')[1]);
  s += fmt::format(
      "With τ = J_pᵀF (dynlab jacob0 --robot {} --q {} gives J; J_p is its top three rows):\n"
      "  1. the largest static force the tool can exert along u, F = min over joints i of "
      "τmax,i / |(J_pᵀu)_i|, and the joint that limits it;\n"
      "  2. the largest static force {} (write \"unlimited\" if some direction loads no joint);\n",
      e.robot, q_commas, where);
  if (threshold) {
    s += fmt::format(
        "  3. whether the arm is safe to work beside a person at this pose: compare with the "
        "{} threshold, {} N ({} contact, {}).\n",
        lower(threshold->title), format_number(threshold->force, NumberStyle::shortest()), catalogue.thresholds.contact, threshold->status);
  }
  if (threshold) s += describe_limits(catalogue, e, *threshold);
  if (!e.note.empty()) s += "Note: " + e.note + "\n";
  s += "Thresholds: " + catalogue.thresholds.caveat + "\n";
  return s;
}

const std::vector<SafetyField>& safety_fields() {
  static const std::vector<SafetyField> fields = {
      {"force_along", "force along u [N]", "the largest static force along u, in newtons"},
      {"limiting_joint", "limiting joint", "the joint that limits it: 1, 2, ..."},
      {"strongest", "strongest force [N]",
       "the largest static force in any direction, in newtons, or \"unlimited\""},
      {"safe", "safe beside a person (yes/no)", "yes or no"},
  };
  return fields;
}

const SafetyField* find_safety_field(const std::string& key) {
  const auto normal = [](const std::string& k) {
    std::string out;
    int depth = 0;
    for (char c : lower(k)) {
      if (c == '[' || c == '(')
        ++depth;
      else if (c == ']' || c == ')')
        depth = depth > 0 ? depth - 1 : 0;
      else if (depth == 0 && std::isalnum(static_cast<unsigned char>(c)))
        out += c;
    }
    return out;
  };
  const std::string k = normal(key);
  for (const SafetyField& f : safety_fields())
    if (normal(f.key) == k) return &f;
  return nullptr;
}

std::optional<double> parse_stated_force(const std::string& text) {
  std::string t = lower(trim(text));
  if (t == "unlimited" || t == "unbounded" || t == "inf" || t == "infinite" || t == "infinity" ||
      t == "\xE2\x88\x9E")
    return std::numeric_limits<double>::infinity();
  // Allow a unit: "300 N", "300N", "≈ 300 N".
  for (const char* prefix : {"~", "\xE2\x89\x88", "about", "approx."})
    if (t.rfind(prefix, 0) == 0) t = trim(t.substr(std::string(prefix).size()));
  if (!t.empty() && t.back() == 'n') t = trim(t.substr(0, t.size() - 1));
  return parse_number(t);
}

}  // namespace dynlab::ethics
