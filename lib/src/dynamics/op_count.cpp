// Operation counts (op_count.hpp): rne()'s passes and lagrange_inverse_dynamics()'s autodiff run
// on the counting scalar of counted_scalar.hpp, through the same templates the double versions
// run (newton_euler_passes.hpp, lagrange_terms.hpp), and the tally read off.
#include "dynlab/dynamics/op_count.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include "counted_scalar.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/fkine.hpp"  // check_size
#include "lagrange_terms.hpp"
#include "newton_euler_passes.hpp"

namespace dynlab {

namespace {

using op_count_detail::Counted;
using op_count_detail::tally;
using CountedJoints = Eigen::Matrix<Counted, Eigen::Dynamic, 1, 0, max_joints, 1>;
using CountedMat = Eigen::Matrix<Counted, Eigen::Dynamic, Eigen::Dynamic, 0, max_joints, max_joints>;

/// NewtonEulerData on the counting scalar.
struct CountedNewtonEulerData {
  std::array<Eigen::Matrix<Counted, 3, 3>, max_joints> R;
  std::array<Vec3T<Counted>, max_joints> P, omega, omega_dot, v_dot, v_dot_c, F, N, f, n;
  CountedJoints tau, tau_rigid;
  Eigen::Matrix<Counted, 6, 1> base_wrench;
};

/// LagrangeTerms on the counting scalar.
struct CountedLagrangeTerms {
  CountedMat M;
  std::vector<CountedMat> dM_dq;
  CountedMat M_dot, C;
  CountedJoints G;
};

/// Every joint's θ, cos θ, sin θ on the counting scalar: joint_angle() (kinematics/
/// parent_from_body.hpp), one addition and one cos and one sin per joint.
struct CountedAngles {
  std::array<JointAngleT<Counted>, max_joints> a;
  JointAngleT<Counted> operator[](int i) const { return a[static_cast<std::size_t>(i)]; }
};

CountedJoints counted(const VecX& x) {
  CountedJoints out(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) out(i) = Counted(x(i));
  return out;
}

VecX plain(const CountedJoints& x) {
  VecX out(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) out(i) = x(i).v;
  return out;
}

/// The tally of one run of f on this thread.
template <class F>
OpCount count(F&& f) {
  const OpCount before = tally;
  tally = OpCount{};
  f();
  const OpCount out = tally;
  tally = before;
  return out;
}

}  // namespace

OpCount rne_op_count(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                     VecX* tau) {
  check_size(model, q, "q");
  check_size(model, qd, "qd");
  check_size(model, qdd, "qdd");
  RneOptions options;
  options.friction = false;
  const CountedJoints qd_c = counted(qd), qdd_c = counted(qdd);
  const Vec3T<Counted> v_dot_0 = model.gravity_base().cast<Counted>();
  const Vec3T<Counted> zero = Vec3::Zero().cast<Counted>();
  CountedNewtonEulerData d;
  d.tau.resize(model.n());
  d.tau_rigid.resize(model.n());
  const OpCount out = count([&] {
    CountedAngles angle;
    for (int i = 0; i < model.n(); ++i)
      angle.a[static_cast<std::size_t>(i)] = joint_angle(model.body(i), Counted(q(i)));
    newton_euler_detail::rne_passes<Counted>(model, angle, qd_c, qdd_c, v_dot_0, zero, zero,
                                             options, d);
  });
  if (tau) *tau = plain(d.tau);
  return out;
}

OpCount lagrange_op_count(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                          VecX* tau) {
  check_size(model, q, "q");
  check_size(model, qd, "qd");
  check_size(model, qdd, "qdd");
  const CountedJoints qd_c = counted(qd), qdd_c = counted(qdd);
  CountedJoints tau_c;
  const OpCount out = count([&] {
    CountedLagrangeTerms terms;
    lagrange_detail::lagrange_terms_t<Counted>(model, q, qd_c, LagrangeOptions{}, terms);
    tau_c = lagrange_detail::lagrange_tau_t(terms, qd_c, qdd_c);
  });
  if (tau) *tau = plain(tau_c);
  return out;
}

}  // namespace dynlab
