// Lecture: "Iterative Newton-Euler Dynamic Formulation". The checks, the joint angles and the
// passes of newton_euler_passes.hpp, one line per equation, numbered (1)-(9) as newton_euler.hpp
// lists them, into the workspace d, which a lesson prints (d.omega[i], d.F[i], ...). Ẑ, θ̇ Ẑ and
// a × θ̇ Ẑ are z_hat.hpp's: only z is nonzero.
#include "dynlab/dynamics/newton_euler.hpp"

#include <stdexcept>

#include "dynlab/kinematics/fkine.hpp"
#include "newton_euler_passes.hpp"

namespace dynlab {

namespace {

/// Throws as check_size() does unless q, qd, qdd all have n values, all finite. One pass; the
/// messages come from check_size(), called only when something is wrong.
void check_inputs(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd) {
  const int dof = model.n();
  if (q.size() == dof && qd.size() == dof && qdd.size() == dof) {
    double nan_if_any = 0;  // x * 0 is ±0 for a finite x, NaN for NaN or infinity
    for (int i = 0; i < dof; ++i) nan_if_any += q(i) * 0.0 + qd(i) * 0.0 + qdd(i) * 0.0;
    if (nan_if_any == 0) return;
  }
  check_size(model, q, "q");
  check_size(model, qd, "qd");
  check_size(model, qdd, "qdd");
}

}  // namespace

void rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options, NewtonEulerData& d) {
  check_inputs(model, q, qd, qdd);
  if (!options.fext.allFinite() || (options.gravity && !options.gravity->allFinite()))
    throw std::invalid_argument("fext or gravity has a non-finite value");
  d.dof = model.n();
  d.tau.resize(d.dof);
  d.tau_rigid.resize(d.dof);
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);

  // The two passes, (1)-(9), and the extras: newton_euler_passes.hpp (one template, so that the
  // operation counts of op_count.hpp run this same code).
  const Vec3 v_dot_0 =
      options.gravity ? Vec3(model.base().R.transpose() * *options.gravity) : model.gravity_base();
  const Vec3 f_tip = options.fext.head<3>(), n_tip = options.fext.tail<3>();
  newton_euler_detail::rne_passes<double>(model, angle, qd, qdd, v_dot_0, f_tip, n_tip, options,
                                          d);
}

VecX rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options) {
  NewtonEulerData data;
  rne(model, q, qd, qdd, options, data);
  return data.tau;
}

MatX rne_trajectory(const Model& model, const MatX& q, const MatX& qd, const MatX& qdd,
                    const RneOptions& options, MatX* base_wrenches) {
  if (q.cols() != model.n() || qd.rows() != q.rows() || qd.cols() != q.cols() ||
      qdd.rows() != q.rows() || qdd.cols() != q.cols())
    throw std::invalid_argument("rne: q, qd and qdd must all be M x n with n = " +
                                std::to_string(model.n()));
  MatX tau(q.rows(), model.n());
  if (base_wrenches) base_wrenches->resize(q.rows(), 6);
  NewtonEulerData data;
  VecX qi(model.n()), qdi(model.n()), qddi(model.n());
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    qi = q.row(k).transpose();
    qdi = qd.row(k).transpose();
    qddi = qdd.row(k).transpose();
    rne(model, qi, qdi, qddi, options, data);
    tau.row(k) = data.tau.transpose();
    if (base_wrenches) base_wrenches->row(k) = data.base_wrench.transpose();
  }
  return tau;
}

}  // namespace dynlab
