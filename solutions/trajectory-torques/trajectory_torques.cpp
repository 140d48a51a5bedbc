// Model answer: the torques along jtraj(q0, q1, t) with t in seconds, term by term.
//   q = q0 + Δ (10 s³ − 15 s⁴ + 6 s⁵), s = t/T:  q̇ = dq/ds / T,  q̈ = d²q/ds² / T²,
//   τ = M q̈ + C q̇ + G + F,  F = −τ_f = |G| (B |G| q̇ + Tc).
#include "trajectory_torques.hpp"

#include <cmath>

namespace dynlab::exercise {

Motion jtraj_seconds(const VecX& q0, const VecX& q1, const VecX& t) {
  const double T = t(t.size() - 1);  // the duration: t runs from 0 to T seconds
  const VecX delta = q1 - q0;
  Motion m{MatX(t.size(), q0.size()), MatX(t.size(), q0.size()), MatX(t.size(), q0.size())};
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const double s = t(k) / T;
    m.q.row(k) = (q0 + delta * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5))).transpose();
    m.qd.row(k) = (delta * (30 * s * s - 60 * std::pow(s, 3) + 30 * std::pow(s, 4)) / T).transpose();  // ds/dt = 1/T
    m.qdd.row(k) = (delta * (60 * s - 180 * s * s + 120 * std::pow(s, 3)) / (T * T)).transpose();
  }
  return m;
}

Terms torque_terms(const InverseDynamics& rne, const Model& model, const VecX& q, const VecX& qd,
                   const VecX& qdd) {
  const Eigen::Index n = q.size();
  const VecX zero = VecX::Zero(n);
  Terms terms{rne(q, zero, qdd, Vec3::Zero()), rne(q, qd, zero, Vec3::Zero()),
              rne(q, zero, zero, model.gravity_base()), VecX(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const LinkDynamics& d = model.robot().links[static_cast<std::size_t>(i)].dyn;
    const double G = std::abs(d.G);
    terms.inertial(i) += G * G * d.Jm * qdd(i);  // the rotor's inertia, seen through the gearbox
    const double Tc = qd(i) > 0 ? d.Tc_pos : qd(i) < 0 ? d.Tc_neg : 0.0;
    terms.friction(i) = G * (d.B * G * qd(i) + Tc);  // F = −τ_f: what the motor spends against friction
  }
  return terms;
}

Peak peak_torque(const InverseDynamics& rne, const Model& model, const VecX& q0, const VecX& q1,
                 const VecX& t) {
  const Motion m = jtraj_seconds(q0, q1, t);
  Peak peak;
  double largest = -1;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Terms s = torque_terms(rne, model, m.q.row(k).transpose(), m.qd.row(k).transpose(), m.qdd.row(k).transpose());
    const VecX tau = s.inertial + s.coriolis + s.gravity + s.friction;
    for (Eigen::Index i = 0; i < tau.size(); ++i) {
      if (std::abs(tau(i)) <= largest) continue;
      largest = std::abs(tau(i));
      peak.t = t(k);
      peak.joint = static_cast<int>(i) + 1;
      peak.tau = tau(i);
      const double sign = tau(i) < 0 ? -1.0 : 1.0;
      const double values[] = {s.inertial(i), s.coriolis(i), s.gravity(i), s.friction(i)};
      peak.term = 1;
      for (int term = 2; term <= 4; ++term)
        if (sign * values[term - 1] > sign * values[peak.term - 1]) peak.term = term;
      peak.term_value = values[peak.term - 1];
    }
  }
  return peak;
}

}  // namespace dynlab::exercise
