// Lesson 1: the acceleration of a rigid body (lecture: "Acceleration of a Rigid Body", "Linear
// acceleration", "Angular acceleration"), term by term, and checked against the lecture's limit
// definitions taken with a small Δt. Every number comes from lib's rigid_body and motion_sampling.
#include <fmt/format.h>

#include <cmath>

#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/kinematics/motion_sampling.hpp"
#include "dynlab/util/number_format.hpp"
#include "lesson.hpp"

using namespace dynlab;

namespace {

/// The worked example (dynlab/examples): every default of this lesson.
const examples::RotatingBody& example() {
  return examples::rotating_body();
}

/// Each option is empty unless given: then the example's value is used exactly.
struct Args {
  std::string figures;  ///< --figures DIR
  std::string omega, omega_dot, rpy;
  std::string point, point_velocity, point_acceleration;
  std::string origin_acceleration;
  std::string c_omega, c_omega_dot;
  double h = 1e-3;
  bool json = false;
};

nlohmann::json v3(const Vec3& v) { return cli::json_vector(v); }  // refuses NaN and infinity

using lesson::csv;

/// An error's size: two significant digits are all it needs.
std::string error_size(double value) { return format_number(value, NumberStyle::significant(2)); }

/// A parameter as a person types it: 30, 0.5, 1e-05.
std::string typed(double value) { return format_number(value, NumberStyle::shortest()); }

nlohmann::json fd_json(const FiniteDifference& d, const Vec3& formula) {
  return {{"value", v3(d.value)}, {"error_bound", d.error_bound}, {"h", d.h},
          {"difference", (d.value - formula).norm()}};
}

int run(const Args& a) {
  const examples::RotatingBody& e = example();
  const Vec3 rpy = lesson::vector_or(a.rpy, "--rpy", e.rpy);
  FrameMotion B;
  B.R = a.rpy.empty() ? e.body.R : rpy_to_matrix(rpy);
  B.omega = lesson::vector_or(a.omega, "--omega", e.body.omega);
  B.omegadot = lesson::vector_or(a.omega_dot, "--omega-dot", e.body.omegadot);
  B.vdot = lesson::vector_or(a.origin_acceleration, "--origin-acceleration", e.body.vdot);
  const PointMotion Q{
      lesson::vector_or(a.point, "--point", e.point.position),
      lesson::vector_or(a.point_velocity, "--point-velocity", e.point.velocity),
      lesson::vector_or(a.point_acceleration, "--point-acceleration", e.point.acceleration)};
  const Vec3 c_omega = lesson::vector_or(a.c_omega, "--c-omega", e.wheel_omega),
             c_omega_dot = lesson::vector_or(a.c_omega_dot, "--c-omega-dot", e.wheel_omegadot);
  constexpr double longest_step = 0.5;  // s: beyond it the differences say nothing about t = 0
  if (!(a.h > 0) || !std::isfinite(a.h) || a.h > longest_step)
    throw cli::UsageError(fmt::format("--h must be a positive step of at most {} s", typed(longest_step)));
  const bool fixed = Q.velocity.isZero(0) && Q.acceleration.isZero(0);

  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  page.title("Lesson 1 — Acceleration of a rigid body");
  page.text("A body {B} moves relative to a frame {A}: its origin accelerates, it turns with ᴬΩ_B and\n"
            "spins up with ᴬΩ̇_B. How fast does a point Q of the body accelerate, seen from {A}?");
  page.text(fmt::format(
      "The worked example (the defaults): an arm on a turntable, {}° round from {{A}}'s x axis,\n"
      "turning at {} rad/s and speeding up at {} rad/s², on a cart accelerating at {} m/s²;\n"
      "Q sits {} m out on it. Its numbers are {}:\n{}.",
      typed(e.rpy.z() * 180 / M_PI), typed(e.body.omega.norm()), typed(e.body.omegadot.norm()),
      typed(e.body.vdot.norm()), typed(e.point.position.norm()), examples::to_string(e.provenance.source),
      e.provenance.note));

  page.section("Definitions: accelerations are the time derivatives of velocities");
  page.equation("ᴮV̇_Q = d/dt ᴮV_Q = lim_{Δt→0} (ᴮV_Q(t + Δt) − ᴮV_Q(t)) / Δt");
  page.equation("ᴬΩ̇_B = d/dt ᴬΩ_B = lim_{Δt→0} (ᴬΩ_B(t + Δt) − ᴬΩ_B(t)) / Δt");
  page.text("  For a link i seen from the universe frame {U}: v̇_i = ᵁV̇_iORG and ω̇_i = ᵁΩ̇_i.");

  page.section("The motion at this instant");
  page.matrix("ᴬ_BR = rpy(" + csv(rpy) + ")", B.R);
  page.vector("ᴬΩ_B", B.omega, "rad/s", "--omega");
  page.vector("ᴬΩ̇_B", B.omegadot, "rad/s²", "--omega-dot");
  page.vector("ᴬV̇_BORG", B.vdot, "m/s²", "--origin-acceleration");
  page.vector("ᴮQ", Q.position, "m", "--point, in {B}");
  page.vector("ᴮV_Q", Q.velocity, "m/s", fixed ? "--point-velocity: Q is fixed in the body" : "--point-velocity");
  page.vector("ᴮV̇_Q", Q.acceleration, "m/s²", "--point-acceleration");
  doc = {{"lesson", "rigid-body-acceleration"}, {"R", cli::json_rows(B.R)}, {"omega", v3(B.omega)},
         {"omega_dot", v3(B.omegadot)}, {"origin_acceleration", v3(B.vdot)}, {"point", v3(Q.position)},
         {"point_velocity", v3(Q.velocity)}, {"point_acceleration", v3(Q.acceleration)}};

  page.section("Linear acceleration of Q");
  page.equation("ᴬV̇_Q = ᴬV̇_BORG + ᴬΩ̇_B × ᴬ_BR ᴮQ + ᴬΩ_B × (ᴬΩ_B × ᴬ_BR ᴮQ)");
  page.equation("        + 2 ᴬΩ_B × ᴬ_BR ᴮV_Q + ᴬ_BR ᴮV̇_Q");
  page.text("  The first line is the lecture's formula for a point fixed in the body; the second adds\n"
            "  what a point moving in {B} (a bead sliding along the arm) feels as well.");
  const PointAccelerationTerms t = point_acceleration(B, Q);
  const PointVelocityTerms vel = point_velocity(B, Q);
  page.vector("ᴬ_BR ᴮQ", B.R * Q.position, "m", "Q from {B}'s origin, along {A}'s axes");
  page.vector("origin", t.origin, "m/s²", "ᴬV̇_BORG: the whole body is carried along");
  page.vector("tangential", t.tangential, "m/s²", "ᴬΩ̇_B × ᴬ_BR ᴮQ: the spin-up pushes Q round");
  page.vector("centripetal", t.centripetal, "m/s²", "ᴬΩ_B × (ᴬΩ_B × ᴬ_BR ᴮQ): towards the axis");
  page.vector("Coriolis", t.coriolis, "m/s²",
              fixed ? "2 ᴬΩ_B × ᴬ_BR ᴮV_Q: Q is fixed in {B}" : "2 ᴬΩ_B × ᴬ_BR ᴮV_Q");
  page.vector("relative", t.relative, "m/s²", fixed ? "ᴬ_BR ᴮV̇_Q: zero as well" : "ᴬ_BR ᴮV̇_Q");
  page.vector("ᴬV̇_Q", t.total, "m/s²", "the sum");
  page.vector("ᴬV_Q", vel.total, "m/s", "Q's velocity, for comparison");
  page.text(fmt::format("  |ᴬV̇_Q| = {} m/s². Neither the origin's velocity ᴬV_BORG nor Q's velocity ᴬV_Q\n"
                        "  enters: only Q's velocity within the body, ᴮV_Q, does (in the Coriolis term).",
                        format_number(t.total.norm())));
  doc["linear"] = {{"r", v3(B.R * Q.position)}, {"origin", v3(t.origin)}, {"tangential", v3(t.tangential)},
                   {"centripetal", v3(t.centripetal)}, {"coriolis", v3(t.coriolis)},
                   {"relative", v3(t.relative)}, {"total", v3(t.total)}, {"velocity", v3(vel.total)}};

  page.section("Check: the definition itself, with a small Δt = h");
  page.text("  Sample a motion that has exactly this state at t = 0 and difference Q's position twice:");
  page.equation("ᴬ_BR(t) = exp(ᴬΩ_B t + ½ ᴬΩ̇_B t²) ᴬ_BR,   ᴬP_BORG(t) = ½ ᴬV̇_BORG t²");
  page.equation("ᴮQ(t) = ᴮQ + ᴮV_Q t + ½ ᴮV̇_Q t²,   x(t) = ᴬP_BORG(t) + ᴬ_BR(t) ᴮQ(t)");
  page.equation("ᴬV̇_Q ≈ (x(h) − 2 x(0) + x(−h)) / h²");
  const PoseFunction B_of_t = quadratic_pose(B.R, Vec3::Zero(), Vec3::Zero(), B.vdot, B.omega, B.omegadot);
  const PathFunction Q_of_t = quadratic_path(Q.position, Q.velocity, Q.acceleration);
  const FiniteDifference fd = finite_difference_point_acceleration(B_of_t, Q_of_t, 0, a.h);
  page.vector("formula", t.total, "m/s²");
  page.vector(fmt::format("h = {} s", typed(a.h)), fd.value, "m/s²", "finite difference");
  page.text(fmt::format("  |difference| = {} m/s²  ≤  bound {} m/s²  (Richardson: h against 2h, + rounding)",
                        error_size((fd.value - t.total).norm()), error_size(fd.error_bound)));
  page.text("\n  The error of the central difference falls as h²: ten times smaller h, a hundred times\n"
            "  smaller error, until rounding (≈ ε|x|/h²) takes over.");
  page.text("        h      |difference|     bound");
  nlohmann::json convergence = nlohmann::json::array();
  for (double h : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const FiniteDifference d = finite_difference_point_acceleration(B_of_t, Q_of_t, 0, h);
    const double error = (d.value - t.total).norm();
    page.text(fmt::format("  {:>9}   {:>12}   {:>9}  m/s²", typed(h), error_size(error), error_size(d.error_bound)));
    convergence.push_back({{"h", h}, {"difference", error}, {"error_bound", d.error_bound}});
  }
  doc["linear_fd"] = fd_json(fd, t.total);
  doc["convergence"] = convergence;

  page.section("Angular acceleration: a frame {C} turning relative to {B}");
  page.text("  A wheel at Q spins about the arm's x axis (--c-omega, --c-omega-dot, in {B}).");
  page.equation("ᴬΩ_C = ᴬΩ_B + ᴬ_BR ᴮΩ_C");
  page.equation("ᴬΩ̇_C = ᴬΩ̇_B + ᴬ_BR ᴮΩ̇_C + ᴬΩ_B × ᴬ_BR ᴮΩ_C");
  const AngularVelocityTerms w = angular_velocity(B.R, B.omega, c_omega);
  const AngularAccelerationTerms wd = angular_acceleration(B.R, B.omega, B.omegadot, c_omega, c_omega_dot);
  page.vector("ᴮΩ_C", c_omega, "rad/s", "--c-omega");
  page.vector("ᴮΩ̇_C", c_omega_dot, "rad/s²", "--c-omega-dot");
  page.vector("ᴬΩ_C", w.total, "rad/s", "angular velocities add");
  page.vector("frame", wd.frame, "rad/s²", "ᴬΩ̇_B");
  page.vector("relative", wd.relative, "rad/s²", "ᴬ_BR ᴮΩ̇_C");
  page.vector("cross", wd.cross, "rad/s²", "ᴬΩ_B × ᴬ_BR ᴮΩ_C: the axis is turned");
  page.vector("ᴬΩ̇_C", wd.total, "rad/s²", "the sum");
  page.text("  The cross term is why a spinning wheel on a turning arm needs a torque even when neither\n"
            "  spin changes: its angular velocity vector changes direction.");
  const PoseFunction C_in_B =
      quadratic_pose(Mat3::Identity(), Q.position, Vec3::Zero(), Vec3::Zero(), c_omega, c_omega_dot);
  const FiniteDifference fd_w = finite_difference_angular_acceleration(compose_poses(B_of_t, C_in_B), 0, a.h);
  page.equation("ᴬΩ̇_C ≈ (ᴬΩ_C(h) − ᴬΩ_C(−h)) / 2h,   ᴬΩ_C(t) ≈ log(ᴬ_CR(t + h) ᴬ_CR(t − h)ᵀ) / 2h");
  page.vector(fmt::format("h = {} s", typed(a.h)), fd_w.value, "rad/s²", "finite difference of ᴬ_CR = ᴬ_BR ᴮ_CR");
  page.text(fmt::format("  |difference| = {} rad/s²  ≤  bound {} rad/s²", error_size((fd_w.value - wd.total).norm()),
                        error_size(fd_w.error_bound)));
  doc["angular_velocity"] = {{"frame", v3(w.frame)}, {"relative", v3(w.relative)}, {"total", v3(w.total)}};
  doc["angular"] = {{"c_omega", v3(c_omega)}, {"c_omega_dot", v3(c_omega_dot)}, {"frame", v3(wd.frame)},
                    {"relative", v3(wd.relative)}, {"cross", v3(wd.cross)}, {"total", v3(wd.total)}};
  doc["angular_fd"] = fd_json(fd_w, wd.total);

  page.try_this("--point-velocity 0.1,0,0 lets Q slide out along the arm: the Coriolis term appears,\n"
                "sideways, twice Ω × V. --omega-dot 0,0,0 --origin-acceleration 0,0,0 leaves only the\n"
                "centripetal −Ω²r.");
  lesson::FigureState drawn;  // the figure draws this run's body and point
  drawn.rotating_body = e;
  drawn.rotating_body->rpy = rpy;
  drawn.rotating_body->body = B;
  drawn.rotating_body->point = Q;
  drawn.rotating_body->wheel_omega = c_omega;
  drawn.rotating_body->wheel_omegadot = c_omega_dot;
  lesson::write_figures(a.figures, {"rigid-body"}, drawn);
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "lesson-rigid-body-acceleration"); code >= 0) return code;
  const examples::RotatingBody& e = example();
  CLI::App app(
      fmt::format(
          "Lesson 1: the acceleration of a point of a moving body, term by term, and the\n"
          "composition of angular accelerations, each checked against finite differences.\n"
          "Default: an arm at {}° turning at Ω = [{}] rad/s, Ω̇ = [{}] rad/s², on a cart\n"
          "accelerating at {} m/s²; Q = [{}] m in the arm; a wheel spinning at {} rad/s on it.",
          typed(e.rpy.z() * 180 / M_PI), csv(e.body.omega), csv(e.body.omegadot), typed(e.body.vdot.norm()),
          csv(e.point.position), typed(e.wheel_omega.norm())),
      "lesson-rigid-body-acceleration");
  Args a;
  app.add_option("--omega", a.omega, "ᴬΩ_B, X,Y,Z (rad/s, in {A})")->default_str(csv(e.body.omega));
  app.add_option("--omega-dot", a.omega_dot, "ᴬΩ̇_B, X,Y,Z (rad/s², in {A})")
      ->default_str(csv(e.body.omegadot));
  app.add_option("--rpy", a.rpy, "ᴬ_BR as roll,pitch,yaw (rad)")->default_str(csv(e.rpy));
  app.add_option("--point", a.point, "ᴮQ, X,Y,Z (m, in {B})")->default_str(csv(e.point.position));
  app.add_option("--point-velocity", a.point_velocity, "ᴮV_Q (m/s, in {B})")
      ->default_str(csv(e.point.velocity));
  app.add_option("--point-acceleration", a.point_acceleration, "ᴮV̇_Q (m/s², in {B})")
      ->default_str(csv(e.point.acceleration));
  app.add_option("--origin-acceleration", a.origin_acceleration, "ᴬV̇_BORG (m/s², in {A})")
      ->default_str(csv(e.body.vdot));
  app.add_option("--c-omega", a.c_omega, "ᴮΩ_C of the wheel {C} (rad/s, in {B})")
      ->default_str(csv(e.wheel_omega));
  app.add_option("--c-omega-dot", a.c_omega_dot, "ᴮΩ̇_C (rad/s², in {B})")
      ->default_str(csv(e.wheel_omegadot));
  app.add_option("--h", a.h, "finite-difference step Δt (s)")->capture_default_str();
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-rigid-body-acceleration", [&] { return run(a); });
}
