#include "dynlab/grader/assignment.hpp"

#include <cmath>
#include <stdexcept>

namespace dynlab::grader {

namespace {

OutputSpec out(const std::string& name, const std::string& symbol, Layout layout, const std::string& equation,
               const std::string& unit = "", bool angular = false) {
  return {name, 1e-6, 1e-6, equation, symbol, layout, unit, angular};
}

std::vector<Assignment> make() {
  return {
      {"rigid-body-acceleration", "rigid_body_acceleration", "Acceleration of a rigid body", false,
       {{"point_acceleration", 10,
         {out("A_vdot_Q", "ᴬV̇_Q", Layout::components, "ᴬV̇_Q = ᴬV̇_BORG + ᴬΩ_B × (ᴬΩ_B × ᴬ_BR ᴮQ) + ᴬΩ̇_B × ᴬ_BR ᴮQ")}},
        {"angular_acceleration", 10, {out("A_omegadot_C", "ᴬΩ̇_C", Layout::components, "ᴬΩ̇_C = ᴬΩ̇_B + ᴬ_BR ᴮΩ̇_C + ᴬΩ_B × ᴬ_BR ᴮΩ_C")}}}},
      {"inertia-tensors", "inertia_tensors", "Inertia tensors", false,
       {{"box_inertia", 10, {out("I", "I", Layout::matrix, "I_xx = ∭(y² + z²) ρ dV, I_xy = ∭ x y ρ dV, tensor with −I_xy off the diagonal")}},
        {"parallel_axis", 10, {out("I_A", "ᴬI", Layout::matrix, "ᴬI = ᶜI + m (P_Cᵀ P_C 𝟙 − P_C P_Cᵀ)")}}}},
      {"newton-euler", "newton_euler", "The iterative Newton-Euler formulation", false,
       {{"outward_pass", 10,
         {out("omega", "ω", Layout::per_link, "ⁱ⁺¹ωᵢ₊₁ = ⁱ⁺¹ᵢR ⁱωᵢ + θ̇ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁", "rad/s", true),
          out("omega_dot", "ω̇", Layout::per_link, "ⁱ⁺¹ω̇ᵢ₊₁ = ⁱ⁺¹ᵢR ⁱω̇ᵢ + ⁱ⁺¹ᵢR ⁱωᵢ × θ̇ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁ + θ̈ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁", "rad/s²", true),
          out("v_dot", "v̇", Layout::per_link, "ⁱ⁺¹v̇ᵢ₊₁ = ⁱ⁺¹ᵢR (ⁱω̇ᵢ × ⁱPᵢ₊₁ + ⁱωᵢ × (ⁱωᵢ × ⁱPᵢ₊₁) + ⁱv̇ᵢ)", "m/s²"),
          out("v_dot_c", "v̇_C", Layout::per_link, "ⁱ⁺¹v̇_Cᵢ₊₁ = ⁱ⁺¹ω̇ᵢ₊₁ × ⁱ⁺¹P_Cᵢ₊₁ + ⁱ⁺¹ωᵢ₊₁ × (ⁱ⁺¹ωᵢ₊₁ × ⁱ⁺¹P_Cᵢ₊₁) + ⁱ⁺¹v̇ᵢ₊₁", "m/s²"),
          out("F", "F", Layout::per_link, "ⁱ⁺¹Fᵢ₊₁ = mᵢ₊₁ ⁱ⁺¹v̇_Cᵢ₊₁", "N"),
          out("N", "N", Layout::per_link, "ⁱ⁺¹Nᵢ₊₁ = ᶜI ⁱ⁺¹ω̇ᵢ₊₁ + ⁱ⁺¹ωᵢ₊₁ × ᶜI ⁱ⁺¹ωᵢ₊₁", "N·m", true)}},
        {"inward_pass", 10,
         {out("f", "f", Layout::per_link, "ⁱfᵢ = ⁱᵢ₊₁R ⁱ⁺¹fᵢ₊₁ + ⁱFᵢ", "N"),
          out("n", "n", Layout::per_link, "ⁱnᵢ = ⁱNᵢ + ⁱᵢ₊₁R ⁱ⁺¹nᵢ₊₁ + ⁱP_Cᵢ × ⁱFᵢ + ⁱPᵢ₊₁ × ⁱᵢ₊₁R ⁱ⁺¹fᵢ₊₁", "N·m", true),
          out("tau", "τ", Layout::per_joint, "τᵢ = ⁱnᵢᵀ ⁱẐᵢ", "N·m")}},
        {"rne", 20, {out("tau", "τ", Layout::per_joint, "outward iterations, then inward iterations, τᵢ = ⁱnᵢᵀ ⁱẐᵢ", "N·m")}}}},
      {"equations-of-motion", "equations_of_motion", "The equations of motion from inverse dynamics", true,
       {{"inertia_matrix", 10, {out("M", "M", Layout::matrix, "column j of M(q) = rne(q, 0, e_j) without gravity")}},
        {"gravity_torque", 10, {out("G", "G", Layout::per_joint, "G(q) = rne(q, 0, 0)")}},
        {"velocity_torque", 10, {out("Cqd", "C q̇", Layout::per_joint, "C(q, q̇) q̇ = rne(q, q̇, 0) without gravity")}}}},
      {"lagrange", "lagrange", "The Lagrangian formulation of the two-link and RP arms", false,
       {{"two_link_inertia", 10, {out("M", "M", Layout::matrix, "k = ½ θ̇ᵀ M(θ) θ̇")}},
        {"two_link_gravity", 10, {out("G", "G", Layout::per_joint, "G = ∂u/∂θ")}},
        {"two_link_kinetic_energy", 10, {out("k", "k", Layout::scalar, "k = Σ ½ m v_Cᵀ v_C + ½ ωᵀ I ω")}},
        {"two_link_coriolis", 10,
         {out("C", "C", Layout::matrix, "C_kj = Σᵢ ½ (∂M_kj/∂θᵢ + ∂M_ki/∂θⱼ − ∂M_ij/∂θ_k) θ̇ᵢ, h = −m₂l₁lc₂s₂")}},
        {"two_link_torque", 10, {out("tau", "τ", Layout::per_joint, "τ = M θ̈ + C θ̇ + G: the time derivative of ∂ℒ/∂θ̇, minus ∂ℒ/∂θ (Euler-Lagrange)")}},
        // The second mechanism: the planar RP arm, q = (θ, d).
        {"rp_inertia", 5, {out("M", "M", Layout::matrix, "k = ½ (m₁lc₁² + I₁ + I₂ + m₂d²) θ̇² + ½ m₂ḋ² = ½ q̇ᵀ M q̇")}},
        {"rp_gravity", 5, {out("G", "G", Layout::per_joint, "u = (m₁lc₁ + m₂d) g sin θ, G = ∂u/∂q")}},
        {"rp_coriolis", 10,
         {out("C", "C", Layout::matrix, "C_kj = Σᵢ ½ (∂M_kj/∂qᵢ + ∂M_ki/∂qⱼ − ∂M_ij/∂q_k) q̇ᵢ, ∂M₁₁/∂d = 2m₂d")}},
        {"rp_torque", 10, {out("tau", "τ", Layout::per_joint, "τ = M q̈ + C q̇ + G: τ₂ = m₂d̈ − m₂dθ̇² + m₂g sin θ")}}}},
      {"statics", "statics", "Static forces", false,
       {{"joint_torques", 10, {out("tau", "τ", Layout::per_joint, "τ = J(q)ᵀ F")}},
        {"joint_torques_from_force", 10, {out("tau", "τ", Layout::per_joint, "τ = J_pᵀ F (the upper half of J)")}},
        {"two_link_tip_torques", 10, {out("tau", "τ", Layout::per_joint, "τ = Jᵀ F_tip, Jᵀ = [−l₁s₁ − l₂s₁₂, l₁c₁ + l₂c₁₂; −l₂s₁₂, l₂c₁₂]")}}}},
      // The toolbox session's second half (issue 18): F(q̇), the payload, Wb, JᵀW and the motors.
      {"toolbox-dynamics", "toolbox_dynamics", "The toolbox session: friction, payload, base wrench, JᵀW, motor inertia", false,
       {{"friction_torque", 10, {out("tau_f", "τ_f", Layout::per_joint, "τ_f = −|G| (B |G| q̇ + Tc), Tc = Tc+ or Tc− by the sign of q̇; F(q̇) = −τ_f")}},
        {"payload", 10,
         {out("m", "m", Layout::per_joint, "payload(m, p): the last link's mass becomes m (replaced, not added)"),
          out("r", "r", Layout::per_link, "payload(m, p): the last link's centre of mass becomes p, in its own frame")}},
        {"base_wrench_at_rest", 10,
         {out("f", "Wb force", Layout::components, "f = Σ mᵢ g (the base carries the whole weight at rest)"),
          out("n", "Wb moment", Layout::components, "n = Σ p_Cᵢ × mᵢ g, p_Cᵢ in frame {0}")}},
        {"external_wrench_torque", 10, {out("tau", "τ", Layout::per_joint, "τ = J_e(q)ᵀ W, W = fext in the end-effector frame")}},
        {"motor_inertia", 5, {out("Jm_link", "G²Jm", Layout::per_joint, "the link-side motor inertia G² Jm")}},
        {"inertial_torque", 5, {out("tau", "τ", Layout::per_joint, "itorque(q, q̈) = (M(q) + diag(G²Jm)) q̈")}}}},
      // Torques along a real trajectory (issue 18): jtraj in seconds, τ(t) term by term, the peak.
      {"trajectory-torques", "trajectory_torques", "Torques along a trajectory: jtraj in seconds, M q̈, C q̇, G, F and the peak", true,
       {{"jtraj_seconds", 10,
         {out("q", "q", Layout::matrix, "q = q₀ + (q₁ − q₀)(10s³ − 15s⁴ + 6s⁵), s = t/T"),
          out("qd", "q̇", Layout::matrix, "q̇ = dq/ds · 1/T (rad/s)"),
          out("qdd", "q̈", Layout::matrix, "q̈ = d²q/ds² · 1/T² (rad/s²)")}},
        {"torque_terms", 10,
         {out("inertial", "M q̈", Layout::per_joint, "M(q) q̈ = rne(q, 0, q̈) without gravity, plus G²Jm q̈ on the diagonal"),
          out("coriolis", "C q̇", Layout::per_joint, "C(q, q̇) q̇ = rne(q, q̇, 0) without gravity"),
          out("gravity", "G", Layout::per_joint, "G(q) = rne(q, 0, 0) with gravity"),
          out("friction", "F", Layout::per_joint, "F(q̇) = −τ_f = |G| (B |G| q̇ + Tc)")}},
        {"peak_torque", 10,
         {out("tau", "τ at the peak", Layout::scalar, "the largest |τ| over every sample and joint, τ = M q̈ + C q̇ + G + F, signed"),
          out("joint", "the peak's joint", Layout::scalar, "the joint of the largest |τ|, counted from 1"),
          out("t", "t at the peak", Layout::scalar, "the time of the sample with the largest |τ| (s)"),
          out("term", "the peak's term", Layout::scalar, "1 M q̈, 2 C q̇, 3 G, 4 F: the largest term times the sign of τ"),
          out("term_value", "that term's value", Layout::scalar, "the dominant term's value at the peak, signed")}}}},
  };
}

}  // namespace

bool within_tolerance(const OutputSpec& spec, double expected, double actual) {
  return std::abs(actual - expected) <= spec.abs_tol + spec.rel_tol * std::abs(expected);
}

const OutputSpec* find_output(const Assignment& assignment, const std::string& function, const std::string& output) {
  for (const FunctionSpec& f : assignment.functions)
    if (f.name == function)
      for (const OutputSpec& o : f.outputs)
        if (o.name == output) return &o;
  return nullptr;
}

const OutputSpec* trace_output(const std::string& quantity) {
  const Assignment& ne = find_assignment("newton-euler");
  for (const char* function : {"outward_pass", "inward_pass"})
    if (const OutputSpec* o = find_output(ne, function, quantity)) return o;
  return nullptr;
}

const FunctionSpec& Assignment::function(const std::string& function_name) const {
  for (const FunctionSpec& f : functions)
    if (f.name == function_name) return f;
  throw std::invalid_argument("assignment " + name + " has no function '" + function_name + "'");
}

const std::vector<Assignment>& assignments() {
  static const std::vector<Assignment> all = make();
  return all;
}

const Assignment& find_assignment(const std::string& name) {
  std::string known;
  for (const Assignment& a : assignments()) {
    if (a.name == name) return a;
    known += (known.empty() ? "" : ", ") + a.name;
  }
  throw std::invalid_argument("unknown assignment '" + name + "' (known: " + known + ")");
}

}  // namespace dynlab::grader
