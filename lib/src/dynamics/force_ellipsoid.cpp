// The force ellipsoid Fᵀ J_p J_pᵀ F ≤ 1 from the singular values of J_p (force_ellipsoid.hpp).
#include "dynlab/dynamics/force_ellipsoid.hpp"

#include <Eigen/SVD>
#include <limits>

#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/planar_2r.hpp"

namespace dynlab {

namespace {

/// 1/σ, infinite for a σ that is zero to rounding against the largest.
template <class V>
V reciprocal(const V& sigma) {
  V out = sigma;
  const double tiny = 1e-12 * (sigma.maxCoeff() > 0 ? sigma.maxCoeff() : 1.0);
  for (Eigen::Index i = 0; i < sigma.size(); ++i)
    out(i) = sigma(i) > tiny ? 1.0 / sigma(i) : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace

ForceEllipsoid force_ellipsoid(const Model& model, const VecX& q) {
  JointJacobian J;
  jacob0(model, q, J);
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, max_joints> Jp = J.topRows<3>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(Jp), Eigen::ComputeFullU);
  Vec3 sigma = Vec3::Zero();  // fewer than 3 joints: the missing singular values are 0
  sigma.head(svd.singularValues().size()) = svd.singularValues();
  ForceEllipsoid out;
  // σ descending, so 1/σ ascending: reverse to put the largest semi-axis first.
  const Vec3 s = reciprocal(sigma);
  for (int i = 0; i < 3; ++i) {
    out.axes.col(i) = svd.matrixU().col(2 - i);
    out.semi_axes(i) = s(2 - i);
  }
  return out;
}

ForceEllipse2 planar_2r_force_ellipse(double l1, double l2, const Eigen::Vector2d& theta) {
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(planar_2r_jacobian(l1, l2, theta),
                                              Eigen::ComputeFullU);
  const Eigen::Vector2d s = reciprocal(Eigen::Vector2d(svd.singularValues()));
  ForceEllipse2 out;
  out.axes.col(0) = svd.matrixU().col(1);
  out.axes.col(1) = svd.matrixU().col(0);
  out.semi_axes = Eigen::Vector2d(s(1), s(0));
  return out;
}

}  // namespace dynlab
